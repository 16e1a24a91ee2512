"""Parameter studies: wheelsoil.sweep (docs/python.md, "Parameter studies").

The variants, their validation, resumption and tables are the library's (the StudyPlan of the
compiled module, shared with `wheelsoil sweep`). This file only runs them: on local processes, or
as one Dask task per variant on a cluster. A task carries its inputs (the scenario's text and the
grid and profile files it names) and brings its outputs back as bytes, so the workers need no
shared file system; each variant's outputs land in DIRECTORY/<variant>/ on the caller's machine.
"""
import concurrent.futures
import multiprocessing
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import tomllib

from . import _overrides, _paths, _wheelsoil


class StudyError(Exception):
    """A study that cannot start (e.g. no Dask where a client was asked for)."""


def split_sets(sets):
    """The command line's --set list as (axes, plain): KEY=V1,V2 (commas at the top level) is an
    axis {KEY: [V1, V2]}, KEY=VALUE a plain override."""
    axes, plain = {}, []
    for s in sets:
        key, eq, value = s.partition("=")
        if not eq or not key:
            raise _wheelsoil.InputError(f"--set {s}: expected KEY=VALUE or KEY=V1,V2,...")
        values = _wheelsoil.split_top_level(value)
        if len(values) == 1:
            plain.append(s)
        else:
            axes[key] = values
    return axes, plain


def _input_files(scenario, overrides):
    """The files a scenario names (domain.grid, and `file` of every curve of type "profile", in
    the scenario and in its grid file), relative to the scenario's folder as written."""
    found = []

    def walk(table, folder):
        if isinstance(table, dict):
            if table.get("type") == "profile" and isinstance(table.get("file"), str):
                found.append(os.path.normpath(os.path.join(folder, table["file"])))
            for value in table.values():
                walk(value, folder)
        elif isinstance(table, list):
            for value in table:
                walk(value, folder)

    root = tomllib.loads(scenario.read_text()) if scenario else {}
    grid = root.get("domain", {}).get("grid")
    for o in overrides:
        key, _, value = o.partition("=")
        if key == "domain.grid":
            grid = value.strip().strip("\"'")
    walk(root, "")
    if isinstance(grid, str):
        found.append(os.path.normpath(grid))
        grid_path = scenario.parent / grid if scenario else pathlib.Path(grid)
        walk(tomllib.loads(grid_path.read_text()), os.path.dirname(grid))
    return sorted(set(found))


def _payload(scenario, overrides, threads):
    """What a task needs: the scenario's text and files, and the variant's overrides."""
    files = {}
    for relative in _input_files(scenario, overrides):
        if os.path.isabs(relative):
            continue  # an absolute path must be on a file system the workers share
        files[relative] = ((scenario.parent if scenario else pathlib.Path(".")) / relative).read_bytes()
    return {"scenario_name": scenario.name if scenario else None,
            "scenario_text": scenario.read_bytes() if scenario else None,
            "files": files, "overrides": list(overrides), "threads": threads,
            "version": _wheelsoil.__version__}


def run_variant(payload):
    """One variant, in a folder of its own (a task on a worker, or a local process): its outputs
    as {relative path: bytes}, its exit status (0 ran, 1 failed, 2 bad input) and, for a variant
    that left no summary, why it failed."""
    from . import Scenario, Simulation  # on a worker: the module that unpickled this function

    with tempfile.TemporaryDirectory(prefix="wheelsoil-variant-") as tmp:
        tmp = pathlib.Path(tmp)
        inputs = tmp / "inputs"
        path = None
        if payload["scenario_text"] is not None:
            path = inputs / payload["scenario_name"]
            path.parent.mkdir(parents=True)
            path.write_bytes(payload["scenario_text"])
        for relative, data in payload["files"].items():
            target = inputs / relative
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)
        run_dir = tmp / "run"
        exit_status, failure = 0, ""
        try:
            if payload["version"] != _wheelsoil.__version__:
                raise _wheelsoil.InputError(f"the worker has wheelsoil {_wheelsoil.__version__}, the study "
                                            f"{payload['version']}: install one version everywhere")
            scenario = Scenario.load(str(path) if path else None, payload["overrides"])
            summary = Simulation(scenario, threads=payload["threads"]).run(str(run_dir), figures=False)
            exit_status = 0 if summary.get("run", {}).get("status") == "completed" else 1
        except _wheelsoil.InputError as e:
            exit_status, failure = 2, f"failed: bad input: {e}"
        except Exception as e:  # a failed variant is reported in the table; the others go on
            exit_status, failure = 1, f"failed: {type(e).__name__}: {e}"
        outputs = {}
        if run_dir.is_dir():
            for f in sorted(run_dir.rglob("*")):
                if f.is_file():
                    outputs[str(f.relative_to(run_dir))] = f.read_bytes()
        return {"exit_status": exit_status, "failure": failure, "files": outputs}


def _store(directory, outcome):
    """A variant's outputs into its folder, replacing what a previous run of it left there (only
    reached with overwrite or resume: check_directory refuses a folder that holds a run otherwise)."""
    if directory.exists():
        shutil.rmtree(directory)
    directory.mkdir(parents=True)
    for relative, data in outcome["files"].items():
        target = directory / relative
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)


def _row(plan, k, columns):
    """The variant's row of sweep.csv as Python values."""
    v = plan.variant(k)
    row = {"variant": v["name"]}
    for key, value in v["values"].items():
        row[key] = value
        row[key + "_si"] = v["values_si"][key]
    results = v["results"] or {}
    for name in columns:
        wheel, dot, column = name.rpartition(".")
        if dot and isinstance(results.get("wheels"), dict):
            row[name] = (results["wheels"].get(wheel) or {}).get(column)
        else:
            row[name] = results.get(name)
    row["status"] = v["status"]
    return row


def _base(base, overrides):
    """The scenario file and the plain overrides of a study's base: a path, None (the reference
    landing) or a Scenario (its file and its overrides, before `overrides`)."""
    extra = _overrides.assignments(overrides) if overrides else []
    if isinstance(base, _wheelsoil.Scenario):
        return (pathlib.Path(base.file) if base.file else None), list(base.overrides) + extra
    return (pathlib.Path(base) if base is not None else None), extra


def _report(name, outcome_row, quiet, done, total):
    if quiet:
        return
    print(f"wheelsoil sweep: [{done}/{total}] {name}: {outcome_row['status']}, "
          f"{outcome_row['wall_seconds']:.3g} s", file=sys.stderr)
    for w in outcome_row["warnings"]:
        print(f"wheelsoil sweep: {name}: warning: {w}", file=sys.stderr)


def _executor(client, jobs):
    """The local processes: started by a fork server, a fresh process that imports the module and
    forks the workers, not by forking the caller, whose OpenMP and thread-team threads a forked
    child would lack."""
    if client is not None:
        return None
    return concurrent.futures.ProcessPoolExecutor(max_workers=jobs or os.cpu_count() or 1,
                                                  mp_context=multiprocessing.get_context("forkserver"))


def sweep(base, axes, client=None, directory="out/study", overrides=None, overwrite=False, resume=False,
          jobs=None, threads=1, quiet=False, as_dataframe=True):
    """Runs the Cartesian product of `axes` ({"wheel.radius": ["20 in", "30 in"], ...}) of the
    scenario `base` (a path, None for the reference landing, or a Scenario) with `overrides` on
    every variant, and returns the table of sweep.csv (a pandas DataFrame where pandas is
    installed and `as_dataframe`, else a list of dicts).

    client: None runs the variants on local processes (`jobs` at a time, default the cores); a
    dask.distributed Client submits one task per variant and gathers them as they complete.
    directory: each variant's outputs go to DIRECTORY/<variant>/, the tables to
    DIRECTORY/sweep.csv and sweep.json, the comparison figures beside them.
    overwrite: replace a previous study there; resume: keep its variants that completed with this
    version and their inputs, run the others anew. threads: of each variant's run.
    A variant that fails is reported with its status; the others go on. Raises InputError for bad
    input before anything runs."""
    path, plain = _base(base, overrides)
    axis_list = [(key, [_overrides.toml_value(v) for v in values]) for key, values in axes.items()]
    plan = _wheelsoil.StudyPlan(str(path) if path else None, axis_list, plain)
    directory = pathlib.Path(directory)
    plan.check_directory(str(directory), overwrite, resume)
    directory.mkdir(parents=True, exist_ok=True)
    total, done, pending = plan.size, 0, []
    for k in range(total):
        folder = directory / plan.variant(k)["name"]
        if resume and plan.holds_completed_run(k, str(folder)):
            plan.set_outcome(k, str(folder), 0)
            done += 1
            if not quiet:
                print(f"wheelsoil sweep: {folder.name}: completed before, not run again", file=sys.stderr)
        else:
            pending.append(k)
    if not quiet:
        where = f"the Dask cluster of {client.scheduler.address}" if client is not None else "local processes"
        print(f"wheelsoil sweep: {len(pending)} of {total} variants of {path or 'the reference landing'} on "
              f"{where}, into {directory}", file=sys.stderr)
    payloads = {k: _payload(path, plan.variant(k)["overrides"], threads) for k in pending}
    executor = _executor(client, jobs)
    try:
        if client is not None:
            from distributed import as_completed
            futures = {client.submit(run_variant, payloads[k], pure=False,
                                     key=f"wheelsoil-{plan.variant(k)['name']}-{os.urandom(4).hex()}"): k
                       for k in pending}
            finished = as_completed(futures)
        else:
            futures = {executor.submit(run_variant, payloads[k]): k for k in pending}
            finished = concurrent.futures.as_completed(futures)
        for future in finished:
            k = futures[future]
            folder = directory / plan.variant(k)["name"]
            try:
                outcome = future.result()
            except Exception as e:  # the task itself failed (a worker lost, a pickling error)
                outcome = {"exit_status": 1, "failure": f"failed: task error: {type(e).__name__}: {e}", "files": {}}
            _store(folder, outcome)
            plan.set_outcome(k, str(folder), outcome["exit_status"], outcome["failure"])
            done += 1
            _report(folder.name, plan.variant(k), quiet, done, total)
    finally:
        if executor is not None:
            executor.shutdown(cancel_futures=True)
        plan.write_tables(str(directory))
    if plan.figures:
        script = pathlib.Path(os.environ.get("WHEELSOIL_SCRIPTS") or _paths.SCRIPTS) / "plot_sweep.py"
        subprocess.run(["/usr/bin/python3", str(script), str(directory)], check=False,
                       stdout=subprocess.DEVNULL if quiet else None)
    columns = plan.result_columns()
    rows = [_row(plan, k, columns) for k in range(total)]
    if as_dataframe:
        try:
            import pandas
        except ImportError:
            return rows
        return pandas.DataFrame(rows)
    return rows
