"""The Python API against the command line and against itself (docs/python.md)."""
import csv
import gc
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import wheelsoil
from conftest import ROOT, SHORT


def short(**more):
    return wheelsoil.Scenario.load(None, {**SHORT, **more})


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def cli_assignments(overrides):
    return [a for pair in (("--set", s) for s in wheelsoil._overrides.assignments(overrides)) for a in pair]


def test_units_as_in_toml():
    # 30 in is 0.762 m exactly (1 in = 0.0254 m by definition); the reference wheel's is 23 in.
    s = wheelsoil.Scenario.load(None, {"wheel.radius": "30 in"})
    assert s.inputs["wheel"]["radius"] == pytest.approx(0.762, rel=1e-15)
    assert s.input_units["wheel.radius"] == "m"
    as_list = wheelsoil.Scenario.load(None, ["wheel.radius=30 in"])
    assert as_list.inputs == s.inputs
    assert wheelsoil.Scenario.load().inputs["wheel"]["radius"] == pytest.approx(23 * 0.0254, rel=1e-15)


def test_bad_input_names_the_key():
    with pytest.raises(wheelsoil.InputError, match="wheel.radius"):
        wheelsoil.Scenario.load(None, {"wheel.radius": "thirty"})
    with pytest.raises(wheelsoil.InputError, match="no-such.toml"):
        wheelsoil.Scenario.load("no-such.toml")
    with pytest.raises(ValueError):  # InputError is a ValueError
        wheelsoil.Scenario.load(None, {"solver.no_such_key": 1})


def test_history_is_that_of_the_command_line(tmp_path, program):
    # The same scenario through `wheelsoil run` and through Simulation.run: the same bytes (one
    # implementation); and the rows kept while stepping hold the values history.csv prints to
    # 9 significant digits (the file's format: a relative difference below 5e-9).
    overrides = {**SHORT, "output.probes": [[1.2, 0.2]]}
    subprocess.run([program, "run", "-q", "-o", str(tmp_path / "cli"), *cli_assignments(overrides)], check=True)
    ran = wheelsoil.Simulation(wheelsoil.Scenario.load(None, overrides))
    summary = ran.run(str(tmp_path / "py"))
    assert summary["run"]["status"] == "completed"
    written = sorted(str(p.relative_to(tmp_path / "cli")) for p in (tmp_path / "cli").rglob("*") if p.is_file())
    assert {"history.csv", "contacts.csv", "probes.csv", "surface.csv", "fields.pvd"} <= set(written)
    for name in written:
        if name != "summary.json":  # its wall time and directory differ
            assert (tmp_path / "cli" / name).read_bytes() == (tmp_path / "py" / name).read_bytes(), name
    cli = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert cli["results"] == summary["results"]
    header, rows = read_csv(tmp_path / "cli" / "history.csv")
    kept = ran.history()  # the rows run() wrote, kept as they were written
    assert list(kept) == header and len(kept["time"]) == len(rows)
    np.testing.assert_allclose(kept["drag_ratio"], [float(r[header.index("drag_ratio")]) for r in rows],
                               rtol=5e-9, atol=1e-300)

    sim = wheelsoil.Simulation(wheelsoil.Scenario.load(None, overrides))
    while sim.step(7):
        pass
    assert sim.stop_reason == cli["results"]["end_reason"]
    history = sim.history()
    assert list(history) == header
    for k, name in enumerate(header):
        printed = np.array([float(r[k]) for r in rows])
        np.testing.assert_allclose(history[name], printed, rtol=5e-9, atol=1e-300, err_msg=name)
    stepped = sim.summary()
    assert stepped["run"]["status"] == "completed"
    assert stepped["results"]["peak_drag_ratio"] == cli["results"]["peak_drag_ratio"]
    assert stepped["results"]["mean_drag_ratio"] == cli["results"]["mean_drag_ratio"]


def test_summary_while_stepping():
    sim = wheelsoil.Simulation(short())
    assert sim.summary()["run"]["status"] == "running"
    sim.run_until(0.001)
    assert sim.time >= 0.001 and sim.stop_reason is None
    partial = sim.summary()
    assert partial["results"]["steps"] == sim.steps and partial["results"]["end_time"] == sim.time
    assert partial["results"]["peak_drag_ratio"] > 0.0  # the wheel is in contact from the first steps
    assert len(sim.contacts()["x"]) > 0


def test_fields_are_views_without_copies():
    sim = wheelsoil.Simulation(short())
    f = sim.fields()
    nodes, elements = f["ux"].shape, f["sxx"].shape
    assert nodes == (elements[0] + 1, elements[1] + 1)
    for name, a in f.items():
        assert not a.flags.writeable and not a.flags.owndata, name
        with pytest.raises(ValueError):
            a[0, 0] = 1.0
    before = f["uy"].copy()
    sim.step(5)
    again = sim.fields()
    # The same memory, now holding the state after five more steps.
    assert again["uy"].__array_interface__["data"][0] == f["uy"].__array_interface__["data"][0]
    assert np.shares_memory(f["syy"], again["syy"])
    assert not np.array_equal(before, f["uy"])
    # A view keeps its simulation alive: the arrays stay readable after the last name is gone.
    kept = f["uy"]
    final = kept.copy()
    del sim, f, again
    gc.collect()
    np.testing.assert_array_equal(kept, final)


def test_nodal_forces_balance_the_soil_at_rest():
    # The soil alone under gravity, at rest on its geostatic state (model.md 2.4): the residual
    # force balances gravity and the stresses at every node, so the total force m a is round-off
    # against a node's weight (below 1e-9 of m g, the residual force's own balance).
    sim = wheelsoil.Simulation(wheelsoil.Scenario.load(None, {"wheel.enabled": False, "boundaries.bottom": "roller"}))
    sim.step(3)
    f, mass = sim.nodal_forces(), sim.fields()["mass"]
    free = ~np.isnan(f["fy"])
    assert free.any() and np.isnan(f["fy"]).any()  # the bottom's rollers prescribe vy
    weight = mass * 9.81
    assert np.all(np.abs(f["fy"][free]) <= 1e-9 * weight[free])


def test_views_stay_valid_through_remaps():
    # An ALE soil's remaps rewrite the arrays in place (docs/python.md, "Fields"): a view taken
    # before them reads the remapped state.
    s = wheelsoil.Scenario.load(str(ROOT / "scenarios" / "plastic-speed-sweep.toml"),
                                {"solver.mesh_motion": "ale", "solver.end_time": "4 ms", "output.figures": False})
    sim = wheelsoil.Simulation(s)
    f = sim.fields()
    addresses = {k: v.__array_interface__["data"][0] for k, v in f.items()}
    sim.run_until(0.004)
    assert sim.summary()["derived"]["ale_remaps"] > 0
    after = sim.fields()
    for name, address in addresses.items():
        assert after[name].__array_interface__["data"][0] == address, name
        np.testing.assert_array_equal(after[name], f[name])


def test_two_simulations_on_two_threads_give_each_the_bytes_of_one_alone():
    # Dask's threaded workers step several simulations in one process: with the GIL released
    # while stepping, each must be what it is alone, bit for bit.
    def history(s):
        sim = wheelsoil.Simulation(s, threads=1)
        sim.run_until(s.inputs["solver"]["end_time"])
        return sim.history()

    scenarios = [short(), short(**{"wheel.radius": "26 in"})]
    alone = [history(s) for s in scenarios]
    together = [None, None]

    def work(k):
        together[k] = history(scenarios[k])

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(alone, together):
        assert list(a) == list(b)
        for name in a:
            assert np.array_equal(a[name], b[name], equal_nan=True), name


def interrupt_soon(delay=0.2):
    timer = threading.Timer(delay, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_stepping_between_steps():
    # The soil alone (no wheel to reach the end of the domain) for ten simulated seconds: minutes.
    sim = wheelsoil.Simulation(wheelsoil.Scenario.load(None, {"solver.end_time": "10 s", "domain.refine": 2,
                                                               "wheel.enabled": False}))
    interrupt_soon()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        sim.run_until(10.0)
    # Within the signal check's period (50 ms) and a step of the 2x grid (well under a second).
    assert time.monotonic() - started < 5.0
    assert 0.0 < sim.time < 10.0
    steps = sim.steps
    assert sim.step(1) == 1 and sim.steps == steps + 1  # the run goes on where it stopped


def test_ctrl_c_in_run_leaves_a_checkpoint_that_restarts_to_the_same_bytes(tmp_path):
    # An interrupted run() stops as the command line's does on SIGINT: "interrupted", with a
    # checkpoint; run(restart=True) continues it to the bytes of a run never interrupted.
    # A landing on a 60-ft strip for 0.4 s: about a second on one thread here, so that the
    # interruption at 0.1 s comes while it runs, with a margin of ten.
    s = wheelsoil.Scenario.load(None, {**SHORT, "solver.end_time": "0.4 s", "domain.refine": 2,
                                       "domain.length": "60 ft", "domain.nodes_x": 221, "output.vtk": False})
    whole = wheelsoil.Simulation(s, threads=1).run(str(tmp_path / "whole"))
    assert whole["run"]["wall_seconds"] > 0.2
    with pytest.raises(KeyboardInterrupt):
        interrupt_soon(0.1)
        wheelsoil.Simulation(s, threads=1).run(str(tmp_path / "cut"))
    summary = json.loads((tmp_path / "cut" / "summary.json").read_text())
    assert summary["run"]["status"] == "interrupted" and "KeyboardInterrupt" in summary["results"]["end_reason"]
    assert (tmp_path / "cut" / "checkpoint.bin").exists()
    done = wheelsoil.Simulation(s, threads=1).run(str(tmp_path / "cut"), restart=True)
    assert done["run"]["status"] == "completed"
    assert (tmp_path / "cut" / "history.csv").read_bytes() == (tmp_path / "whole" / "history.csv").read_bytes()


def test_checkpoint_error_and_run_once(tmp_path):
    with pytest.raises(wheelsoil.CheckpointError):
        wheelsoil.Simulation(short()).run(str(tmp_path / "none"), restart=True)
    sim = wheelsoil.Simulation(short())
    sim.run(str(tmp_path / "once"), figures=False)
    with pytest.raises(wheelsoil.InputError, match="make a new Simulation"):
        sim.step()
    refused = wheelsoil.Simulation(short())
    with pytest.raises(wheelsoil.InputError, match="holds"):
        refused.run(str(tmp_path / "once"))  # never overwrites unless asked
    assert len(refused.history()["time"]) == 1 and refused.step() == 1  # a refused run() leaves it as it was
    wheelsoil.Simulation(short()).run(str(tmp_path / "once"), overwrite=True, figures=False)


def test_an_inverted_element_is_its_own_exception():
    # A soil a thousand times softer than soil A under the same wheel: its time step is 500 times
    # the reference's and the top row under the wheel turns inside out within a step or two.
    sim = wheelsoil.Simulation(short(**{"soil.E2": "0.02 MPa"}))
    with pytest.raises(wheelsoil.InvertedElementError, match="inverted"):
        sim.run_until(0.05)
    assert sim.stop_reason.startswith("stopped: element") and sim.step() == 0
    assert sim.summary()["run"]["status"].startswith("stopped: element")
    assert sim.summary()["run"]["mesh_quality"] == "degraded"
