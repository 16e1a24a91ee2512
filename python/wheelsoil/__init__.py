"""wheelsoil: transient, high-speed wheel-soil interaction (docs/python.md).

    import wheelsoil
    s = wheelsoil.Scenario.load("scenarios/landing-gear-367-80.toml", {"solver.end_time": "20 ms"})
    sim = wheelsoil.Simulation(s)
    sim.run_until(0.01)
    sim.history()["drag_ratio"]

Scenario and Simulation are the program's own (the compiled _wheelsoil); sweep runs parameter
studies on local processes or a Dask cluster (wheelsoil.study).
"""
from ._wheelsoil import (  # noqa: F401
    CheckpointError,
    InputError,
    InvertedElementError,
    Scenario,
    Simulation,
    __version__,
)
from .study import sweep  # noqa: F401

__all__ = ["Scenario", "Simulation", "sweep", "InputError", "CheckpointError", "InvertedElementError",
           "__version__"]
