#!/usr/bin/env python3
"""Wall-clock of one 16-variant sweep run three ways on this machine (docs/python.md):

  (a) the command line's local sweep:  PROGRAM sweep ... --jobs 2
  (b) wheelsoil.sweep on local processes:  client=None, jobs=2
  (c) wheelsoil.sweep on a dask.distributed LocalCluster(n_workers=2, threads_per_worker=1,
      processes=True), the cluster's start-up (until its 2 workers are up) timed apart

Usage: /usr/bin/python3 scripts/python_sweep_timing.py PROGRAM WORK_DIR [--repeat N]

PROGRAM is the wheelsoil binary (e.g. build/release/wheelsoil); the module is taken from
<PROGRAM's folder>/python. The sweep is 4 radii x 4 speeds of the reference landing (an empty
scenario file, WORK_DIR/reference.toml, so that all three ways read the same base), refined
(domain.refine = 8) and cut short (solver.end_time = 40 ms) so that a variant takes about 0.5-1 s
on one thread, without figures or VTK. Every variant runs on one thread, two at a time.
Each way writes WORK_DIR/<way>/ (sweep.csv, sweep.json, a folder per variant, replaced on every
run); the script checks that the three sweep.csv files, and each variant's history.csv, are
byte-identical, prints a markdown table (3 significant digits) with the machine, and writes
WORK_DIR/timing.json. With --repeat N each way runs N times and the table gives the fastest.
"""
import argparse
import hashlib
import json
import os
import pathlib
import platform
import subprocess
import sys
import time

RADII = ["20 in", "23 in", "26 in", "30 in"]
SPEEDS = ["60 mph", "75 mph", "95 mph", "115 mph"]
PLAIN = {"solver.end_time": "40 ms", "domain.refine": 8, "output.figures": False, "output.vtk": False}
JOBS = 2
WAYS = [("cli", "command line `wheelsoil sweep --jobs 2`"),
        ("local", "`wheelsoil.sweep(client=None, jobs=2)`"),
        ("dask", "`wheelsoil.sweep` on a Dask LocalCluster (2 workers x 1 thread)")]


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("program", help="the wheelsoil binary (its folder holds python/wheelsoil)")
    p.add_argument("work_dir", help="where the three sweeps and timing.json go")
    p.add_argument("--repeat", type=int, default=1, help="runs of each way; the fastest is reported")
    return p.parse_args()


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.partition(":")[2].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def g3(x):
    return "-" if x is None else f"{x:.3g}"


def toml_text(value):
    """A plain override as the command line's --set VALUE."""
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def run_cli(program, scenario, directory):
    command = [str(program), "sweep", str(scenario),
               "--set", "wheel.radius=" + ",".join(RADII), "--set", "wheel.speed=" + ",".join(SPEEDS)]
    for key, value in PLAIN.items():
        command += ["--set", f"{key}={toml_text(value)}"]
    command += ["-o", str(directory), "--jobs", str(JOBS), "--overwrite", "-q"]
    start = time.perf_counter()
    done = subprocess.run(command)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        print(f"python_sweep_timing.py: the command line sweep exited with {done.returncode}", file=sys.stderr)
    return wall


def run_module(wheelsoil, scenario, directory, client=None):
    start = time.perf_counter()
    df = wheelsoil.sweep(str(scenario), {"wheel.radius": RADII, "wheel.speed": SPEEDS}, client=client,
                         directory=str(directory), overrides=PLAIN, overwrite=True, jobs=JOBS, threads=1,
                         quiet=True)
    wall = time.perf_counter() - start
    failed = df[df["status"] != "completed"]
    if len(failed):
        print(f"python_sweep_timing.py: {len(failed)} variants did not complete:\n{failed[['variant', 'status']]}",
              file=sys.stderr)
    return wall


def start_cluster():
    from distributed import Client, LocalCluster

    start = time.perf_counter()
    cluster = LocalCluster(n_workers=JOBS, threads_per_worker=1, processes=True, dashboard_address=":0")
    client = Client(cluster)
    client.wait_for_workers(JOBS)
    return cluster, client, time.perf_counter() - start


def variant_seconds(directory):
    """The variants' own run times (sweep.json wall_seconds): their sum, s."""
    try:
        sweep = json.loads((directory / "sweep.json").read_text())
    except (OSError, ValueError):
        return None
    seconds = [v.get("wall_seconds") for v in sweep.get("variants", [])]
    return sum(s for s in seconds if isinstance(s, (int, float))) if seconds else None


def compare(work, ways):
    """Whether the ways' sweep.csv and every variant's history.csv are byte-identical."""
    csv = {w: (work / w / "sweep.csv").read_bytes() if (work / w / "sweep.csv").exists() else None for w in ways}
    same_csv = len(set(csv.values())) == 1 and None not in csv.values()
    first = work / ways[0]
    variants = sorted(p.name for p in first.iterdir() if p.is_dir())
    differing = []
    for v in variants:
        files = [work / w / v / "history.csv" for w in ways]
        data = [f.read_bytes() if f.exists() else None for f in files]
        if None in data or len(set(data)) != 1:
            differing.append(v)
    digest = hashlib.sha256(csv[ways[0]]).hexdigest() if csv[ways[0]] is not None else None
    return {"sweep_csv_identical": same_csv, "sweep_csv_sha256": digest,
            "sweep_csv_bytes": {w: (len(b) if b is not None else None) for w, b in csv.items()},
            "variants": len(variants), "history_csv_differing": differing}


def main():
    args = parse_args()
    program = pathlib.Path(args.program).resolve()
    module_dir = program.parent / "python"
    sys.path.insert(0, str(module_dir))
    # The Dask workers are processes of their own: they find the module through PYTHONPATH.
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(module_dir), os.environ.get("PYTHONPATH")]))
    import wheelsoil

    work = pathlib.Path(args.work_dir).resolve()
    work.mkdir(parents=True, exist_ok=True)
    scenario = work / "reference.toml"
    scenario.write_text("# empty: the built-in reference landing (docs/scenario.md)\n")
    n = len(RADII) * len(SPEEDS)
    load_before = os.getloadavg()

    walls = {w: [] for w, _ in WAYS}
    startup = []
    variant_sum = {w: [] for w, _ in WAYS}
    for _ in range(args.repeat):
        walls["cli"].append(run_cli(program, scenario, work / "cli"))
        variant_sum["cli"].append(variant_seconds(work / "cli"))
        walls["local"].append(run_module(wheelsoil, scenario, work / "local"))
        variant_sum["local"].append(variant_seconds(work / "local"))
        cluster, client, seconds = start_cluster()
        startup.append(seconds)
        try:
            walls["dask"].append(run_module(wheelsoil, scenario, work / "dask", client=client))
        finally:
            client.close()
            cluster.close()
        variant_sum["dask"].append(variant_seconds(work / "dask"))
    check = compare(work, [w for w, _ in WAYS])

    machine = {"cpu_count": os.cpu_count(), "cpu": cpu_model(), "platform": platform.platform(),
               "python": platform.python_version(), "load_average_before": [round(x, 2) for x in load_before],
               "load_average_after": [round(x, 2) for x in os.getloadavg()]}
    import dask
    import distributed

    rows, fastest = [], {}
    print("| way | wall s | per variant s |")
    print("|---|---|---|")
    for way, name in WAYS:
        k = walls[way].index(min(walls[way]))
        wall = walls[way][k]
        fastest[way] = variant_sum[way][k]
        rows.append({"way": way, "description": name, "wall_s": wall, "per_variant_s": wall / n,
                     "all_wall_s": walls[way], "variant_run_s_sum": fastest[way],
                     "all_variant_run_s_sum": variant_sum[way]})
        print(f"| {name} | {g3(wall)} | {g3(wall / n)} |")
    print(f"| Dask LocalCluster start-up (not in the row above) | {g3(min(startup))} | - |")
    print()
    print(f"{n} variants ({len(RADII)} radii x {len(SPEEDS)} speeds of the reference landing, "
          + ", ".join(f"{k} = {toml_text(v)}" for k, v in PLAIN.items()) + f"), {JOBS} at a time, 1 thread each; "
          f"fastest of {args.repeat} run(s).")
    if args.repeat > 1:
        print("all runs, wall s: " + "; ".join(f"{way} " + ", ".join(g3(x) for x in walls[way]) for way, _ in WAYS)
              + "; start-up " + ", ".join(g3(x) for x in startup))
    print("the variants' own run times in the fastest run (sweep.json wall_seconds), summed: "
          + ", ".join(f"{way} {g3(fastest[way])} s" for way, _ in WAYS))
    print(f"machine: {machine['cpu_count']} CPUs (os.cpu_count()), {machine['cpu']}; {machine['platform']}; "
          f"Python {machine['python']}, wheelsoil {wheelsoil.__version__}, dask {dask.__version__}, "
          f"distributed {distributed.__version__}; load average {machine['load_average_before'][0]} before, "
          f"{machine['load_average_after'][0]} after")
    if check["sweep_csv_identical"]:
        print(f"sweep.csv: byte-identical in the three ways ({check['sweep_csv_bytes']['cli']} bytes, "
              f"sha256 {check['sweep_csv_sha256'][:16]}...)")
    else:
        print(f"sweep.csv: NOT identical: sizes {check['sweep_csv_bytes']}")
    if check["history_csv_differing"]:
        print(f"history.csv: differs in {len(check['history_csv_differing'])} of {check['variants']} variants: "
              + ", ".join(check["history_csv_differing"]))
    else:
        print(f"history.csv: byte-identical in the three ways for all {check['variants']} variants")

    report = {"variants": n, "axes": {"wheel.radius": RADII, "wheel.speed": SPEEDS},
              "overrides": {k: toml_text(v) for k, v in PLAIN.items()}, "jobs": JOBS, "threads": 1,
              "repeat": args.repeat, "ways": rows, "dask_cluster_startup_s": min(startup),
              "all_dask_cluster_startup_s": startup, "check": check, "machine": machine,
              "versions": {"wheelsoil": wheelsoil.__version__, "dask": dask.__version__,
                           "distributed": distributed.__version__}}
    (work / "timing.json").write_text(json.dumps(report, indent=2) + "\n")
    print(f"wrote {work / 'timing.json'}")
    return 0 if check["sweep_csv_identical"] and not check["history_csv_differing"] else 1


if __name__ == "__main__":
    sys.exit(main())
