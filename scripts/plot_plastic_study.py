#!/usr/bin/python3
"""Tables and figures of the plastic-soil study (docs/plastic-soil.md) from its run directories.

Usage: /usr/bin/python3 scripts/plot_plastic_study.py STUDY_DIR FIGURE_DIR

STUDY_DIR holds the runs of scripts/plastic_study.sh. Per run: the status (summary.json; a run that
reached its end time with the wheel deeper than its radius is reported as "fell through": the wheel
left the mesh), the end time, the mean drag ratio (summary.json results.mean_drag_ratio, docs/model.md
10.1: the time integral of the drag over that of the wheel's vertical load, from 10 ms after the
first contact to the end), the peak drag ratio (drag / the soil's vertical force, summary.json), the peak and the final sinkage
and the rut depth (summary.json results.rut_depth: the mean settlement of the surface the wheel has
left). Writes STUDY_DIR/study.csv, prints Markdown tables and draws FIGURE_DIR/plastic-*.png.
"""
import csv
import json
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SPEEDS = (5, 10, 15, 20, 30, 40, 50, 60, 80)
NAN = float("nan")


def load(run):
    h = np.genfromtxt(run / "history.csv", delimiter=",", names=True)
    s = json.loads((run / "summary.json").read_text())
    return h, s


def metrics(run):
    h, s = load(run)
    inputs, res = s["inputs"], s["results"]
    t = h["time"]
    radius = inputs["wheel"]["radius"]
    status = s["run"]["status"]
    fell = float(np.nanmax(h["sinkage"])) > radius
    if status.startswith("stopped"):
        status = "stopped: energy growth" if "energy growth" in status else (
            "stopped: inverted element" if "inverted" in status else "stopped: " + res["end_reason"].replace("stopped by ", ""))
    elif fell:
        status = "fell through"
    mean = res.get("mean_drag_ratio")  # docs/model.md 10.1: from 10 ms after the first contact
    mean = NAN if mean is None else mean
    rut = res.get("rut_depth")
    return {
        "case": run.name, "status": status, "speed": inputs["wheel"]["speed"],
        "end_time": res["end_time"], "mean_drag_ratio": mean, "peak_drag_ratio": res["peak_drag_ratio"],
        "peak_sinkage_mm": 1000.0 * float(np.nanmax(h["sinkage"])), "final_sinkage_mm": 1000.0 * float(h["sinkage"][-1]),
        "rut_depth_mm": 1000.0 * rut if rut is not None else NAN,
        "hourglass_energy_ratio": res.get("hourglass_energy_ratio") if res.get("hourglass_energy_ratio") is not None else NAN,
        "energy_balance_error": res["energy_balance_error"], "wall_seconds": s["run"]["wall_seconds"],
    }


def ok(m):
    return m["status"] == "completed"


COLUMNS = [("status", "status", "{}"), ("end_time", "end time (s)", "{:.3f}"),
           ("mean_drag_ratio", "mean drag ratio", "{:.3f}"), ("peak_drag_ratio", "peak drag ratio", "{:.2f}"),
           ("peak_sinkage_mm", "peak sinkage (mm)", "{:.1f}"), ("final_sinkage_mm", "final sinkage (mm)", "{:.1f}"),
           ("rut_depth_mm", "rut depth (mm)", "{:.1f}"), ("hourglass_energy_ratio", "hour-glass ratio", "{:.2f}")]


def table(rows, label):
    print(f"| {label} | " + " | ".join(c[1] for c in COLUMNS) + " |")
    print("|---|" + "---|" * len(COLUMNS))
    for name, m in rows:
        cells = []
        for k, _, f in COLUMNS:
            v = m[k]
            cells.append("-" if isinstance(v, float) and math.isnan(v) else f.format(v))
        print(f"| {name} | " + " | ".join(cells) + " |")
    print()


def series(by, prefix):
    return [(v, by[f"{prefix}-{v}"]) for v in SPEEDS if f"{prefix}-{v}" in by]


def speed_sweep(by, figdir, c_r):
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 7.5), dpi=110, sharex=True)
    styles = (("towed-a-plastic", "plastic soil A (s_u = 36.8 kPa)", "o-", "C0"),
              ("towed-b-plastic", "plastic soil B (s_u = 55.2 kPa)", "^-", "C2"),
              ("towed-c-plastic", "plastic soil C (s_u = 73.5 kPa)", "v-", "C4"),
              ("towed-a-sls", "viscoelastic soil A (no yield)", "s--", "C1"))
    failed_label = "run stopped (inverted element: its values up to the stop; a wheel through the mesh: at 0)"
    for prefix, label, style, color in styles:
        pts = series(by, prefix)
        good = [(v, m) for v, m in pts if ok(m)]
        bad = [(v, m) for v, m in pts if not ok(m)]
        for ax, key in ((axes[0], "mean_drag_ratio"), (axes[1], "rut_depth_mm")):
            if good:
                ax.plot([v for v, _ in good], [m[key] for _, m in good], style, color=color, label=label, ms=5)
            if bad:
                ax.plot([v for v, _ in bad], [0.0 if m["status"] == "fell through" else m[key] for _, m in bad],
                        "x", color="red", ms=9, mew=2, label=failed_label)
        failed_label = None
    for ax in axes:
        ax.axvline(c_r, color="gray", ls=":", label=f"Rayleigh speed of soil A {c_r:.1f} m/s")
        ax.axvline(20 * 0.5144, color="k", ls="-.", lw=0.8, label="20 kn (drag minimum, TN D-6813)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("mean drag ratio (-)")
    axes[1].set_ylabel("rut depth (mm)")
    axes[1].set_xlabel("towing speed (m/s)")
    axes[0].set_title("Towed rigid 29 x 11.0-10 tire, P = 5000 lbf, 3 m of travel")
    h, lab = axes[0].get_legend_handles_labels()
    axes[1].legend(h, lab, fontsize=7.5, loc="upper right")
    fig.tight_layout()
    fig.savefig(figdir / "plastic-speed.png")
    plt.close(fig)


def surface(run):
    d = np.genfromtxt(run / "surface.csv", delimiter=",", names=True)
    h, _ = load(run)
    return d["x0"], -1000.0 * d["uy"], float(h["x_w"][-1])


def profiles(study, by, figdir):
    panels = [("towed tire on soil A, 20 m/s", [("towed-a-plastic-20", "plastic"), ("towed-a-sls-20", "viscoelastic")]),
              ("towed tire on soil A, 5 m/s", [("towed-a-plastic-5", "plastic"), ("towed-a-sls-5", "viscoelastic")]),
              ("soil-bin wheel on LETE sand, 1 m/s", [("bin-lete-sand-plastic", "Mohr-Coulomb"), ("bin-lete-sand-elastic", "elastic")]),
              ("soil-bin wheel on the clayey soil, 1 m/s", [("bin-clayey-soil-plastic", "Mohr-Coulomb"), ("bin-clayey-soil-elastic", "elastic")])]
    fig, axes = plt.subplots(len(panels), 1, figsize=(7.5, 10), dpi=110)
    for ax, (title, cases) in zip(axes, panels):
        for (case, label), color in zip(cases, ("C0", "C1")):
            if case not in by:
                continue
            x, z, xw = surface(study / case)
            ax.plot(x, z, color=color, lw=1.2, label=f"{label} ({by[case]['status']})")
            ax.axvline(xw, color=color, ls=":", lw=0.8)
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_title(title + " (dotted: final wheel centre)", fontsize=9)
        ax.set_ylabel("elevation (mm)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7.5)
    axes[-1].set_xlabel("initial x of the surface node (m); the wheel moves to +x")
    fig.tight_layout()
    fig.savefig(figdir / "plastic-profiles.png")
    plt.close(fig)


def landings(study, by, figdir):
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 6.5), dpi=110, sharex=True)
    for s, color in zip("abc", ("C0", "C1", "C2")):
        for kind, ls in (("sls", "--"), ("plastic", "-")):
            case = f"landing-{s}-{kind}"
            if case not in by:
                continue
            h, _ = load(study / case)
            lab = f"soil {s.upper()}, {'viscoelastic' if kind == 'sls' else 'plastic'}"
            axes[0].plot(h["time"], 1000.0 * h["sinkage"], ls, color=color, lw=1.1, label=lab)
            axes[1].plot(h["time"], h["vx_w"], ls, color=color, lw=1.1, label=lab)
    axes[0].set_ylabel("sinkage (mm)")
    axes[1].set_ylabel("wheel speed vx (m/s)")
    axes[1].set_xlabel("time (s)")
    axes[0].set_title("Reference landing, 95 mph, 13.9 deg: viscoelastic and plastic soils (s_u = CI/15)")
    for a in axes:
        a.grid(alpha=0.3)
        a.legend(fontsize=7.5)
    fig.tight_layout()
    fig.savefig(figdir / "plastic-landings.png")
    plt.close(fig)


def rayleigh_speed(c_s, nu):
    """Root of the Rayleigh equation (2 - x)^2 = 4 sqrt(1 - x) sqrt(1 - x k), x = (c_R/c_s)^2, k = c_s^2/c_d^2."""
    k = (1 - 2 * nu) / (2 * (1 - nu))
    f = lambda x: (2 - x) ** 2 - 4 * math.sqrt(1 - x) * math.sqrt(1 - k * x)  # noqa: E731
    lo, hi = 0.5, 0.999999
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
    return c_s * math.sqrt(0.5 * (lo + hi))


def main():
    study, figdir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    figdir.mkdir(parents=True, exist_ok=True)
    runs = sorted(p for p in study.iterdir() if (p / "summary.json").exists())
    rows = [(r.name, metrics(r)) for r in runs]
    with open(study / "study.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0][1]))
        w.writeheader()
        w.writerows(m for _, m in rows)
    by = dict(rows)
    table([(n, by[n]) for s in "abc" for n in (f"landing-{s}-sls", f"landing-{s}-plastic") if n in by], "landing")
    table([(n, by[n]) for s in "abc" for n in (f"gear-{s}-sls", f"gear-{s}-plastic") if n in by], "gear landing")
    for prefix in ("towed-a-plastic", "towed-a-sls", "towed-b-plastic", "towed-c-plastic", "default-a-plastic"):
        table([(f"{v} m/s", m) for v, m in series(by, prefix)], prefix)
    table([(n, m) for n, m in rows if n.startswith("robust-")], "30 m/s, plastic A")
    table([(n, m) for n, m in rows if n.startswith("bin-")], "soil bin, 1 m/s")
    s = json.loads((study / "towed-a-sls-10" / "summary.json").read_text())
    c_s = s["derived"]["c_s"]
    c_r = rayleigh_speed(c_s, s["inputs"]["soil"]["poisson"])
    print(f"soil A: c_s = {c_s:.2f} m/s, c_R = {c_r:.2f} m/s, c_d = {s['derived']['c_d']:.1f} m/s")
    print(f"largest energy balance error of the study: {max(m['energy_balance_error'] for _, m in rows):.2g}; "
          f"total run wall time {sum(m['wall_seconds'] for _, m in rows):.1f} s; runs not completed: "
          + (", ".join(f"{n} ({m['status']})" for n, m in rows if not ok(m)) or "none"))
    speed_sweep(by, figdir, c_r)
    profiles(study, by, figdir)
    landings(study, by, figdir)


if __name__ == "__main__":
    main()
