#!/usr/bin/env python3
"""Touch-down speed sweep of the reference landing with wheelsoil.sweep, and a figure of the
drag and sinkage measures against the speed.

Run from the repository root, with the module the build made:

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/speed_sweep.py
    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/speed_sweep.py -o out/my-sweep --overwrite
    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/speed_sweep.py --scheduler tcp://head:8786

Five speeds of the built-in reference landing (docs/model.md 8: the 23-in tire touching down on
soil A; 95 mph is its own speed) run on local processes, or, with --scheduler, as one Dask task
per variant on that cluster (its workers need the same wheelsoil importable). --scenario runs
another scenario file with a single [wheel] instead (e.g. scenarios/landing-gear-367-80.toml,
with --end-time "40 ms" to keep it short). The study goes to DIR (sweep.csv, sweep.json, one
folder per variant) and the figure to DIR/speed_sweep.png. The sweep takes a few seconds on two
cores.
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import wheelsoil  # noqa: E402

SPEEDS = ["45 mph", "60 mph", "75 mph", "95 mph", "115 mph"]
SPEED = "wheel.speed"


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-o", "--output", default="out/examples/speed-sweep", metavar="DIR",
                   help="study directory (default %(default)s)")
    p.add_argument("--overwrite", action="store_true", help="replace a previous study in DIR")
    p.add_argument("--resume", action="store_true",
                   help="continue a previous study in DIR (completed variants are not run again)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="run the variants on the Dask cluster of this scheduler (e.g. tcp://head:8786)")
    p.add_argument("--scenario", metavar="FILE", help="scenario file (default: the built-in reference landing)")
    p.add_argument("--speeds", default=",".join(SPEEDS),
                   help="comma-separated touch-down speeds with units (default %(default)s)")
    p.add_argument("--end-time", metavar="TIME", help="solver.end_time of every variant (e.g. '40 ms')")
    p.add_argument("--jobs", type=int, help="variants at a time on local processes (default: the cores)")
    return p.parse_args()


def plot(df, path, title):
    """Mean drag ratio and filtered peak drag ratio (top) and peak sinkage ratio (bottom) against
    the speed in m/s; a variant without a value (failed, or too short for the mean) is a gap."""
    df = df.sort_values(SPEED + "_si")
    speed = df[SPEED + "_si"].astype(float)
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 6.4), constrained_layout=True)
    top.plot(speed, df["mean_drag_ratio"].astype(float), "o-", label="mean drag ratio")
    top.plot(speed, df["peak_drag_ratio_filtered"].astype(float), "s-", label="filtered peak drag ratio (5 ms mean)")
    top.set_ylabel("drag / vertical force (-)")
    top.legend()
    top.grid(True, alpha=0.3)
    bottom.plot(speed, df["peak_sinkage_ratio"].astype(float), "o-", color="tab:green")
    bottom.set_ylabel("peak sinkage / radius (-)")
    bottom.set_xlabel("touch-down speed, wheel.speed (m/s)")
    bottom.grid(True, alpha=0.3)
    fig.suptitle(title, fontsize="medium")
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    args = parse_args()
    client = None
    if args.scheduler:
        from distributed import Client  # only needed for a cluster
        client = Client(args.scheduler)
    overrides = {"output.figures": False, "output.vtk": False}
    if args.end_time:
        overrides["solver.end_time"] = args.end_time
    speeds = [s.strip() for s in args.speeds.split(",") if s.strip()]
    try:
        df = wheelsoil.sweep(args.scenario, {SPEED: speeds}, client=client, directory=args.output,
                             overrides=overrides, overwrite=args.overwrite, resume=args.resume, jobs=args.jobs)
    except wheelsoil.InputError as e:
        sys.exit(f"speed_sweep.py: {e}")
    finally:
        if client is not None:
            client.close()
    columns = ["variant", SPEED, SPEED + "_si", "mean_drag_ratio", "peak_drag_ratio_filtered",
               "peak_sinkage_ratio", "status"]
    print(df[columns].to_string(index=False, float_format=lambda x: f"{x:.4g}"))
    figure = pathlib.Path(args.output) / "speed_sweep.png"
    title = wheelsoil.Scenario.load(args.scenario).title + "\n(speed sweep)"
    plot(df, figure, title)
    print(f"figure: {figure}")
    return 0 if (df["status"] == "completed").all() else 1


if __name__ == "__main__":
    sys.exit(main())
