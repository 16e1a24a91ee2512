#!/usr/bin/python3
"""The ground-roll study of docs/ground-roll.md: one main-gear tire of a 707-class aircraft rolling
out on unpaved soil A from 42.4 m/s over a 100 m strip (scenarios/ground-roll-367-80.toml: the
landing gear of docs/landing-gear.md with the lift falling with the square of the speed and
20 kN of braking on its share), flat and rough (ISO 8608 classes A to D, one seed each), and flat
with the lift of a touch-down (K_L = 1) instead of the dumped lift (K_L = 0.3), on the
scenario's grid (8.3 cm elements; docs/ground-roll.md says what refining does).

Usage: /usr/bin/python3 scripts/ground_roll_study.py WHEELSOIL STUDY_DIR FIGURE_DIR [--refine N]
       [--strips LABEL,...] [--set KEY=VALUE]...
(default: refine 1, every strip; --set applies to every run)

Runs `WHEELSOIL run` of each strip into STUDY_DIR (replaced) and prints two Markdown tables:
  - per strip: the roll (m), the speed at its end, the roll with the tire off the ground (m: no
    contact node after the first contact), the mean drag ratio and its filtered peak
    (docs/model.md 10.1), the peak sinkage (mm), the filtered peak strut force (kN), the
    residual depression behind the tire (mean and deepest, mm, results.rut_depth and
    rut_depth_max) and the hour-glass energy ratio;
  - along the flat strip: the drag ratio, the sinkage, the strut force and the speed in 20 m
    stretches of the roll (means of the history rows whose axle is in the stretch), which show
    whether they reach a steady value;
  - the flat roll again on windows that follow the tire (scenarios/ground-roll-follow-367-80.toml,
    docs/model.md 2.11: its 20 m window with a 5 m lead, and 40 m windows with leads of 10 and
    20 m) against the 100 m grid: the results, and the drag ratio and sinkage of each in the
    stretches all cover;
and, after them, the wall time of each run's time loop per metre of roll (one thread).
Draws FIGURE_DIR/ground-roll-along.png (drag ratio, sinkage and strut force against the axle's x,
every strip and the window) and FIGURE_DIR/ground-roll-rut.png (the surface before and after the
roll along the strip: flat, class C, and the window's whole runway).
"""
import argparse
import csv
import json
import pathlib
import shutil
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCENARIO = ROOT / "scenarios" / "ground-roll-367-80.toml"
# The same roll on a window that follows the tire (domain.follow_wheel, docs/model.md 2.11): the
# scenario's 20 m window with a 5 m lead, and 40 m windows with 10 and 20 m leads (length m, lead
# m), all of the strip's spacing (1/12 m).
WINDOW_SCENARIO = ROOT / "scenarios" / "ground-roll-follow-367-80.toml"
WINDOWS = [(20, 5), (40, 10), (40, 20)]
# (label, ISO 8608 class or None, extra overrides): the strips, and the flat one with the lift of a
# touch-down (14 CFR 25.473, K_L = 1) instead of the dumped lift of the scenario.
STRIPS = [("flat", None, ())] + [(f"class {c}", c, ()) for c in "ABCD"] + [("flat, K_L = 1", None, ("gear.lift_factor=1.0",))]
STRETCH = 20.0  # m


def rough(letter):
    return f'domain.surface={{ type = "iso8608", from = [0.0, 0.0], to = [100.0, 0.0], class = "{letter}", seed = 1 }}'


def run(program, sets, directory, scenario=SCENARIO):
    """The run's summary; a run that stops (exit status 1) is reported with its status, bad input
    (2) is an error."""
    command = [str(program), "run", str(scenario), "-o", str(directory), "--overwrite", "--quiet", "--threads", "1"]
    for s in list(sets) + ["output.figures=false", "output.vtk=false"]:
        command += ["--set", s]
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode not in (0, 1):
        raise SystemExit(f"ground_roll_study.py: {' '.join(command)} failed:\n{done.stderr}")
    summary = json.loads((directory / "summary.json").read_text())
    return summary, summary["run"]["wall_seconds"]


def history(directory):
    rows = list(csv.DictReader(open(directory / "history.csv")))
    keys = ("time", "x_w", "vx_w", "drag_ratio", "sinkage", "strut_force", "n_contact")
    return {k: [float(r[k]) if r[k] not in ("", "nan") else float("nan") for r in rows] for k in keys}


def surface(directory):
    rows = list(csv.DictReader(open(directory / "surface.csv")))
    return [float(r["x0"]) for r in rows], [float(r["y0"]) for r in rows], [float(r["uy"]) for r in rows]


def mean(values):
    values = [v for v in values if v == v]
    return sum(values) / len(values) if values else float("nan")


def airborne(h):
    """The roll (m) with no contact node after the first contact: the tire off the ground."""
    first = next((k for k, n in enumerate(h["n_contact"]) if n > 0), len(h["x_w"]))
    return sum(h["x_w"][k] - h["x_w"][k - 1] for k in range(first + 1, len(h["x_w"])) if h["n_contact"][k] == 0)


def strip_row(label, summary, h):
    r = summary["results"]
    roll = h["x_w"][-1] - h["x_w"][0]
    status = summary["run"]["status"]
    if status != "completed":  # where and when it stopped, and the first words of why
        why = status.split(' (')[0] + (' inverted' if 'inverted' in status else '')
        return f"| {label} | {roll:.1f} | {h['vx_w'][-1]:.1f} | {why} at t = {r['end_time']:.3f} s |"
    return (f"| {label} | {roll:.1f} | {h['vx_w'][-1]:.1f} | {airborne(h):.1f} | {r['mean_drag_ratio']:.3f} | "
            f"{r['peak_drag_ratio_filtered']:.3f} | {1e3 * r['peak_sinkage']:.1f} | "
            f"{1e-3 * r['peak_strut_force_filtered']:.0f} | {1e3 * r['rut_depth']:.1f} | "
            f"{1e3 * r['rut_depth_max']:.1f} | {r['hourglass_energy_ratio']:.3f} |")


def stretch_mean(h, key, start):
    """The mean of `key` over the history rows whose axle lies in the stretch of the roll from
    `start` (m from the axle's first x)."""
    x0 = h["x_w"][0]
    return mean([h[key][k] for k, x in enumerate(h["x_w"]) if start <= x - x0 < start + STRETCH])


def stretches(h):
    """The starts of the whole stretches of the roll."""
    starts, start = [], 0.0
    while start + STRETCH <= h["x_w"][-1] - h["x_w"][0] + 1e-9:
        starts.append(start)
        start += STRETCH
    return starts


def along_rows(h):
    return [f"| {a:.0f}-{a + STRETCH:.0f} | {stretch_mean(h, 'vx_w', a):.1f} | {stretch_mean(h, 'drag_ratio', a):.3f} | "
            f"{1e3 * stretch_mean(h, 'sinkage', a):.1f} | {1e-3 * stretch_mean(h, 'strut_force', a):.0f} |"
            for a in stretches(h)]


def window_tables(flat, windows, refine):
    """The flat roll on the 100 m grid against the windows that follow the tire: the results, and
    the stretches of the roll all cover."""
    rows = []
    for label, (_, summary, h, _) in [("100 m grid", flat)] + windows:
        r, d = summary["results"], summary["derived"]
        rows.append(f"| {label} | {d['elements']} | {h['x_w'][-1] - h['x_w'][0]:.1f} | {r['mean_drag_ratio']:.3f} | "
                    f"{1e3 * r['peak_sinkage']:.1f} | {1e3 * r['rut_depth']:.1f} | {1e3 * r['rut_depth_max']:.1f} | "
                    f"{r['hourglass_energy_ratio']:.3f} |")
    results = [f"The flat roll on the 100 m grid and on windows that follow the tire (refine {refine})",
               "",
               "| domain | elements | roll (m) | mean drag ratio | peak sinkage (mm) | depression behind (mm) | deepest (mm) "
               "| hour-glass energy ratio |",
               "|---|---|---|---|---|---|---|---|"] + rows
    every = [flat[2]] + [w[2] for _, w in windows]
    common = [a for a in stretches(flat[2]) if all(a in stretches(h) for h in every)]
    names = ["grid"] + [f"{length}/{lead} m" for length, lead in WINDOWS]
    along = ["Along the flat roll, grid and windows, in 20 m stretches",
             "",
             "| roll (m) | " + " | ".join(f"drag ratio, {n}" for n in names) + " | "
             + " | ".join(f"sinkage, {n} (mm)" for n in names) + " |",
             "|---|" + "---|" * (2 * len(names))]
    for a in common:
        along.append(f"| {a:.0f}-{a + STRETCH:.0f} | " + " | ".join(f"{stretch_mean(h, 'drag_ratio', a):.3f}" for h in every)
                     + " | " + " | ".join(f"{1e3 * stretch_mean(h, 'sinkage', a):.1f}" for h in every) + " |")
    return "\n".join(results) + "\n\n" + "\n".join(along)


def study(program, study_dir, figure_dir, refine, strips, extra_sets):
    if study_dir.exists():
        shutil.rmtree(study_dir)
    study_dir.mkdir(parents=True)
    figure_dir.mkdir(parents=True, exist_ok=True)
    runs = []
    for label, letter, extra in STRIPS:
        if strips and label not in strips:
            continue
        directory = study_dir / label.replace(" ", "-").replace(",", "").replace("=", "")
        sets = [f"domain.refine={refine}"] + ([rough(letter)] if letter else []) + list(extra) + list(extra_sets)
        summary, wall = run(program, sets, directory)
        runs.append((label, directory, summary, history(directory), wall))
    table = [f"The roll on each strip (refine {refine}, one thread)",
             "",
             "| strip | roll (m) | end speed (m/s) | airborne (m) | mean drag ratio | peak drag ratio (5 ms) | peak sinkage (mm) "
             "| peak strut force (5 ms, kN) | depression behind (mm) | deepest (mm) | hour-glass energy ratio |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    table += [strip_row(label, summary, h) for label, _, summary, h, _ in runs]
    along = []
    if runs[0][0] == "flat":
        along = [f"Along the flat strip, in {STRETCH:.0f} m stretches of the roll",
                 "",
                 "| roll (m) | speed (m/s) | drag ratio | sinkage (mm) | strut force (kN) |",
                 "|---|---|---|---|---|"] + along_rows(runs[0][3])
    window_text = ""
    if not strips:  # the whole study: the flat roll again, on windows that follow the tire
        windows = []
        for length, lead in WINDOWS:
            directory = study_dir / f"flat-window-{length}-{lead}"
            sets = [f"domain.refine={refine}", f"domain.length={length}", f"domain.nodes_x={12 * length + 1}",
                    f"domain.window_lead={lead}"] + list(extra_sets)
            summary, wall = run(program, sets, directory, WINDOW_SCENARIO)
            label = f"{length} m window, lead {lead} m"
            windows.append((label, (directory, summary, history(directory), wall)))
            runs.append((label, directory, summary, history(directory), wall))
        window_text = "\n\n" + window_tables(runs[0][1:], windows, refine)
    if not strips:  # the figures of the whole study
        draw_along(runs, figure_dir / "ground-roll-along.png")
        draw_rut([runs[0], runs[3], runs[len(STRIPS)]], figure_dir / "ground-roll-rut.png")
    # The wall time of the time loop per metre of roll (summary.json run.wall_seconds; one thread):
    # not a table, as it is the machine's and not the model's.
    walls = ", ".join(f"{label} {1e3 * wall / (h['x_w'][-1] - h['x_w'][0]):.0f}" for label, _, _, h, wall in runs)
    return ("\n".join(table) + "\n\n" + "\n".join(along) + window_text +
            f"\n\nwall time per metre of roll (ms): {walls}")


def draw_along(runs, figure):
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for label, _, _, h, _ in runs:
        axes[0].plot(h["x_w"], h["drag_ratio"], lw=0.8, label=label)
        axes[1].plot(h["x_w"], [1e3 * s for s in h["sinkage"]], lw=0.8, label=label)
        axes[2].plot(h["x_w"], [1e-3 * f for f in h["strut_force"]], lw=0.8, label=label)
    axes[0].set_ylabel("drag ratio D / F_v")
    axes[0].set_ylim(-0.5, 1.5)
    axes[1].set_ylabel("sinkage (mm)")
    axes[2].set_ylabel("strut force (kN)")
    axes[2].set_xlabel("axle position along the strip, x (m)")
    axes[0].legend(fontsize=8, ncol=5)
    axes[0].set_title("Ground roll on soil A from 42.4 m/s (scripts/ground_roll_study.py)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(figure, dpi=110)
    plt.close(fig)


def draw_rut(runs, figure):
    fig, ax = plt.subplots(figsize=(9, 3.5))
    for label, directory, _, _, _ in runs:
        x, y0, uy = surface(directory)
        line, = ax.plot(x, [-1e3 * y for y in y0], lw=0.6, ls=":", label=f"{label}: before")
        ax.plot(x, [-1e3 * (y + u) for y, u in zip(y0, uy)], lw=0.9, color=line.get_color(), label=f"{label}: after")
    ax.set_xlabel("x along the strip (m)")
    ax.set_ylabel("surface elevation (mm, up)")
    ax.set_title("The surface before and after the roll (surface.csv: -(y0 + uy))")
    ax.legend(fontsize=8, ncol=2)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(figure, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("program")
    parser.add_argument("study_dir")
    parser.add_argument("figure_dir")
    parser.add_argument("--refine", type=int, default=1)
    parser.add_argument("--strips", default="", help="labels of the strips to run, comma-separated (default: all)")
    parser.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE")
    args = parser.parse_args()
    strips = [s.strip() for s in args.strips.split(",") if s.strip()]
    print(study(pathlib.Path(args.program), pathlib.Path(args.study_dir), pathlib.Path(args.figure_dir), args.refine,
                strips, args.sets))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
