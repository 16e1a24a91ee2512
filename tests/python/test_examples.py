"""The examples of examples/python run as their README says, and say what the module says."""
import json
import os
import subprocess
import sys

from conftest import ROOT


def run_example(name, *args, cwd):
    env = dict(os.environ)
    return subprocess.run([sys.executable, str(ROOT / "examples" / "python" / name), *args], cwd=cwd, env=env,
                          capture_output=True, text=True, check=True)


def test_speed_sweep_writes_its_study_and_figure(tmp_path):
    run_example("speed_sweep.py", "-o", str(tmp_path / "speeds"), "--speeds", "60 mph,95 mph", cwd=tmp_path)
    sweep = json.loads((tmp_path / "speeds" / "sweep.json").read_text())
    assert [v["status"] for v in sweep["variants"]] == ["completed", "completed"]
    assert sweep["axes"][0]["unit"] == "m/s"
    assert (tmp_path / "speeds" / "speed_sweep.png").stat().st_size > 0


def test_live_contacts_reports_the_peak_of_the_summary(tmp_path):
    import wheelsoil

    done = run_example("live_contacts.py", "--figure", str(tmp_path / "contacts.png"), cwd=tmp_path)
    summary = wheelsoil.Simulation(wheelsoil.Scenario.load())
    summary.run_until(1.0)
    # The example steps the same reference landing: its closing line carries the peak drag ratio
    # of the run, to the digits it prints.
    peak = summary.summary()["results"]["peak_drag_ratio"]
    assert f"{peak:.4g}" in done.stdout
    assert (tmp_path / "contacts.png").stat().st_size > 0
