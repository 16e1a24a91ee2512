"""wheelsoil: transient, high-speed wheel-soil interaction (docs/python.md).

    import wheelsoil
    s = wheelsoil.Scenario.load("scenarios/landing-gear-367-80.toml", {"solver.end_time": "20 ms"})
    sim = wheelsoil.Simulation(s)
    sim.run_until(0.01)
    sim.history()["drag_ratio"]

Scenario and Simulation are the program's own (the compiled _wheelsoil); sweep runs parameter
studies on local processes or a Dask cluster (wheelsoil.study).
"""
import os

# OpenMP's threads wait passively, as the command line's do (src/app/runtime_environment.hpp):
# spinning threads of simulations side by side (a Dask worker's) would burn each other's time
# slices. Read by the OpenMP runtime when the compiled module loads it, so set before the import;
# a value the user set stays.
if "OMP_WAIT_POLICY" not in os.environ and "GOMP_SPINCOUNT" not in os.environ:
    os.environ["OMP_WAIT_POLICY"] = "PASSIVE"

from ._wheelsoil import (  # noqa: E402,F401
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
