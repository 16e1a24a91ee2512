"""Parameter studies: wheelsoil.sweep on local processes and on a Dask cluster, and the command
line's sweep, one implementation (docs/python.md, "Parameter studies")."""
import json
import subprocess

import pytest

import wheelsoil
from conftest import SHORT

# Four variants: two radii and two soils, of which the soil a thousand times softer than soil A
# inverts an element under the wheel within its first steps (test_api.py): two variants fail.
AXES = {"wheel.radius": ["20 in", "26 in"], "soil.E2": ["11.03 MPa", "0.02 MPa"]}


def statuses(table):
    return {row["variant"]: row["status"] for row in table}


@pytest.fixture(scope="module")
def cluster():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as c:
        with distributed.Client(c) as client:
            yield client


def check_table(table, directory):
    assert len(table) == 4
    for row in table:
        failed = row["soil.E2_si"] < 1e5
        assert row["status"].startswith("stopped: element") if failed else row["status"] == "completed", row
        assert failed or row["peak_drag_ratio"] > 0.0  # the wheel touches the soil in its first steps
        assert (directory / row["variant"] / "summary.json").exists()
        assert (directory / row["variant"] / "history.csv").exists()
    assert (directory / "sweep.csv").exists() and (directory / "sweep.json").exists()
    units = {a["key"]: a["unit"] for a in json.loads((directory / "sweep.json").read_text())["axes"]}
    assert units == {"wheel.radius": "m", "soil.E2": "Pa"}


def test_dask_sweep_with_a_failing_variant_and_its_resumption(tmp_path, cluster, capfd):
    table = wheelsoil.sweep(None, AXES, overrides=SHORT, client=cluster, directory=tmp_path, as_dataframe=False)
    check_table(table, tmp_path)
    err = capfd.readouterr().err
    # Each variant's warnings on the console, prefixed by the variant (the failed ones' degraded mesh).
    assert "wheel.radius=20_in,soil.E2=0.02_MPa: warning: the mesh degraded" in err
    # A study is refused in a directory that holds one, unless resumed or overwritten.
    with pytest.raises(wheelsoil.InputError, match="previous sweep"):
        wheelsoil.sweep(None, AXES, overrides=SHORT, client=cluster, directory=tmp_path)
    again = wheelsoil.sweep(None, AXES, overrides=SHORT, client=cluster, directory=tmp_path, resume=True,
                            as_dataframe=False)
    err = capfd.readouterr().err
    # The completed variants are kept; the failed ones run again, to the same outcome.
    assert err.count("completed before, not run again") == 2
    assert "2 of 4 variants" in err
    assert statuses(again) == statuses(table)


def test_local_processes_and_the_command_line_give_the_same_table(tmp_path, program):
    table = wheelsoil.sweep(None, AXES, overrides=SHORT, directory=tmp_path / "py", jobs=2)
    assert len(table) == 4 and "mean_drag_ratio" in table.columns  # a DataFrame where pandas is
    check_table(table.to_dict("records"), tmp_path / "py")
    sets = [a for s in wheelsoil._overrides.assignments(SHORT) for a in ("--set", s)]
    axes = ["--set", "wheel.radius=20 in,26 in", "--set", "soil.E2=11.03 MPa,0.02 MPa"]
    scenario = tmp_path / "reference.toml"
    scenario.write_text("")  # the command line's sweep needs a file: an empty one is the reference
    cli = subprocess.run([program, "sweep", str(scenario), *sets, *axes, "-o", str(tmp_path / "cli"), "-q"])
    assert cli.returncode == 1  # two variants failed
    assert (tmp_path / "py" / "sweep.csv").read_text() == (tmp_path / "cli" / "sweep.csv").read_text()


def test_command_line_sweep_on_a_scheduler(tmp_path, program, cluster):
    scenario = tmp_path / "reference.toml"
    scenario.write_text("")
    sets = [a for s in wheelsoil._overrides.assignments(SHORT) for a in ("--set", s)]
    done = subprocess.run([program, "sweep", str(scenario), *sets, "--set", "wheel.radius=20 in,26 in",
                           "--scheduler", cluster.scheduler.address, "-o", str(tmp_path / "dask"), "-q"])
    assert done.returncode == 0
    rows = (tmp_path / "dask" / "sweep.csv").read_text().splitlines()
    assert len(rows) == 3 and rows[1].endswith(",completed") and rows[2].endswith(",completed")


def test_threads_default_to_one_inside_a_dask_task(cluster):
    def threads():
        return wheelsoil.Simulation(wheelsoil.Scenario.load(None, {"domain.refine": 4})).threads

    assert cluster.submit(threads, pure=False).result() == 1


def test_bad_input_is_refused_before_anything_runs(tmp_path):
    with pytest.raises(wheelsoil.InputError, match="variant wheel.radius=-1"):
        wheelsoil.sweep(None, {"wheel.radius": [0.5, -1]}, directory=tmp_path / "bad")
    assert not (tmp_path / "bad").exists()
