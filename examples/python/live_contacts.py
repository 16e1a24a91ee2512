#!/usr/bin/env python3
"""Step a Simulation of the reference landing in chunks and watch its contact as it runs.

Run from the repository root, with the module the build made:

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/live_contacts.py
    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/live_contacts.py --figure out/examples/contacts.png

After every chunk of steps (sim.step(CHUNK)) it prints the time, the number of soil nodes in
contact with the wheel, the sum of their normal forces (N per metre of the wheel's width) and the
last drag ratio of the history; at the end the run's peak drag ratio (summary results). With
--figure PATH it draws the nodal normal force against x at a few times of the contact into PATH.
Nothing is written but the figure: Simulation.run(DIR) would write the program's outputs.
"""
import argparse
import math
import pathlib
import sys

import wheelsoil


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenario", metavar="FILE", help="scenario file (default: the built-in reference landing)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="sets",
                   help="override a scenario key (repeatable), e.g. --set 'solver.end_time=30 ms'")
    p.add_argument("--chunk", type=int, default=10, help="steps between two lines (default %(default)s)")
    p.add_argument("--figure", metavar="PATH", help="draw normal force vs x at a few times into PATH (PNG)")
    p.add_argument("--curves", type=int, default=5, help="times drawn in the figure (default %(default)s)")
    return p.parse_args()


def fmt(x, spec):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def plot(frames, path, title):
    """Normal force vs x of up to len(frames) contacts, lines coloured by time."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.4), constrained_layout=True)
    cmap = plt.get_cmap("viridis")
    for k, (t, contacts) in enumerate(frames):
        order = contacts["x"].argsort()
        ax.plot(contacts["x"][order], contacts["normal_force"][order] / 1e3, "o-",
                color=cmap(k / max(len(frames) - 1, 1)), label=f"t = {t * 1e3:.1f} ms")
    ax.set_xlabel("x of the contact node (m)")
    ax.set_ylabel("nodal normal force (kN/m of width)")
    ax.set_title(title, fontsize="medium")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def pick(frames, n):
    """n frames spread evenly over those with contact (all of them when there are fewer)."""
    with_contact = [f for f in frames if len(f[1]["node"])]
    if len(with_contact) <= n:
        return with_contact
    return [with_contact[round(k * (len(with_contact) - 1) / (n - 1))] for k in range(n)] if n > 1 else with_contact[:1]


def main():
    args = parse_args()
    try:
        scenario = wheelsoil.Scenario.load(args.scenario, args.sets or None)
    except wheelsoil.InputError as e:
        sys.exit(f"live_contacts.py: {e}")
    for w in scenario.warnings:
        print(f"warning: {w}", file=sys.stderr)
    sim = wheelsoil.Simulation(scenario)
    print(f"{scenario.title}: end time {scenario.inputs['solver']['end_time'] * 1e3:g} ms, "
          f"threads {sim.threads or 'auto (the command line default)'}")
    print(f"{'time ms':>8} {'steps':>6} {'contacts':>8} {'sum Fn kN/m':>12} {'drag ratio':>10}")
    frames = []
    while sim.stop_reason is None:
        if sim.step(args.chunk) == 0:
            break
        contacts = sim.contacts()
        drag = sim.history()["drag_ratio"]
        frames.append((sim.time, contacts))
        print(f"{sim.time * 1e3:8.2f} {sim.steps:6d} {len(contacts['node']):8d} "
              f"{contacts['normal_force'].sum() / 1e3:12.2f} {fmt(float(drag[-1]) if len(drag) else None, '10.4f')}")
    results = sim.summary()["results"]
    print(f"stopped: {sim.stop_reason} at t = {sim.time * 1e3:.2f} ms after {sim.steps} steps")
    print(f"peak drag ratio {fmt(results.get('peak_drag_ratio'), '.4g')} at t = "
          f"{fmt(results.get('t_peak_drag') * 1e3 if results.get('t_peak_drag') is not None else None, '.2f')} ms; "
          f"filtered {fmt(results.get('peak_drag_ratio_filtered'), '.4g')}; "
          f"mean {fmt(results.get('mean_drag_ratio'), '.4g')}")
    if args.figure:
        chosen = pick(frames, args.curves)
        if chosen:
            pathlib.Path(args.figure).parent.mkdir(parents=True, exist_ok=True)
            plot(chosen, args.figure, scenario.title)
            print(f"figure: {args.figure}")
        else:
            print("no contact: no figure", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
