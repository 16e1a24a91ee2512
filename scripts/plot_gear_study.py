#!/usr/bin/python3
"""Tables and figures of the landing-gear study (docs/landing-gear.md) from its run directories.

Usage: /usr/bin/python3 scripts/plot_gear_study.py STUDY_DIR FIGURE_DIR

STUDY_DIR holds the runs of scripts/gear_study.sh. Per run: the mean drag ratio over the window
from 10 ms after the first contact to the end (the time integral of the drag over that of the
vertical soil force for the gear; over P for a towed wheel), the peak sinkage, the spin-up time,
the peak stroke, the peak strut force and the peak load factor (the soil's vertical force on the
tire over the weight of its share). Writes STUDY_DIR/study.csv, prints Markdown tables and draws
FIGURE_DIR/gear-*.png.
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


def load(run):
    h = np.genfromtxt(run / "history.csv", delimiter=",", names=True)
    s = json.loads((run / "summary.json").read_text())
    return h, s


def metrics(run):
    """The study's quantities of one run, as the summary defines them (docs/model.md 10.1)."""
    h, s = load(run)
    inputs, res = s["inputs"], s["results"]
    value = lambda key: float("nan") if res.get(key) is None else res[key]  # noqa: E731
    return {
        "case": run.name, "status": s["run"]["status"], "mesh_quality": s["run"].get("mesh_quality"),
        "speed": inputs["wheel"]["speed"],
        "sink_rate": inputs["wheel"]["speed"] * math.sin(inputs["wheel"]["angle"]),
        "mean_drag_ratio": value("mean_drag_ratio"),
        "peak_sinkage_mm": 1000.0 * float(np.nanmax(h["sinkage"])),
        "bottom_settlement_mm": 1000.0 * value("bottom_settlement"),
        "spin_up_ms": 1000.0 * value("spin_up_time"),
        "peak_stroke_mm": 1000.0 * value("peak_stroke"),
        "peak_strut_force_kN": value("peak_strut_force_filtered") / 1000.0,
        "peak_load_factor": value("peak_load_factor"),
        "peak_load_factor_filtered": value("peak_load_factor_filtered"),
        "end_time": res["end_time"],
        "energy_balance_error": res["energy_balance_error"],
        "hourglass_energy_ratio": res.get("hourglass_energy_ratio"),
    }


COLUMNS = [("mean_drag_ratio", "mean drag ratio", "{:.3f}"), ("peak_sinkage_mm", "peak sinkage (mm)", "{:.1f}"),
           ("bottom_settlement_mm", "bottom settlement (mm)", "{:.1f}"),
           ("spin_up_ms", "spin-up (ms)", "{:.0f}"), ("peak_stroke_mm", "peak stroke (mm)", "{:.0f}"),
           ("peak_strut_force_kN", "peak strut force, 5 ms (kN)", "{:.0f}"),
           ("peak_load_factor_filtered", "peak load factor, 5 ms", "{:.2f}"),
           ("peak_load_factor", "raw peak load factor", "{:.2f}")]


def table(rows, label):
    print(f"| {label} | " + " | ".join(c[1] for c in COLUMNS) + " |")
    print("|---|" + "---|" * len(COLUMNS))
    for name, m in rows:
        cells = [("-" if isinstance(m[k], float) and math.isnan(m[k]) else f.format(m[k])) for k, _, f in COLUMNS]
        print(f"| {name} | " + " | ".join(cells) + " |")
    print()


def histories(study, figdir):
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 8.5), dpi=110, sharex=True)
    for case, label in (("soil-a", "soil A"), ("soil-b", "soil B"), ("soil-c", "soil C")):
        h, s = load(study / case)
        t = h["time"]
        share = (s["inputs"]["gear"]["sprung_mass"] + s["inputs"]["wheel"]["mass"]) * s["inputs"]["solver"]["gravity"]
        axes[0].plot(t, h["drag_ratio"], lw=0.9, label=label)
        axes[1].plot(t, 1000.0 * h["strut_stroke"], lw=1.2, label=label)
        axes[2].plot(t, h["vertical_force"] * s["inputs"]["wheel"]["width"] / share, lw=0.9, label=label)
    axes[0].set_ylabel("drag / vertical force (-)")
    axes[0].set_ylim(-0.5, 2.0)
    axes[1].set_ylabel("strut stroke (mm)")
    axes[2].set_ylabel("load factor (-)")
    axes[2].set_xlabel("time (s)")
    axes[0].set_title("707-class gear tire, 42.4 m/s, 10 ft/s sink rate")
    for a in axes:
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figdir / "gear-soils.png")
    plt.close(fig)


def speed_sweep(rows, figdir, c_s, c_r):
    gear = sorted((m["speed"], m["mean_drag_ratio"]) for n, m in rows if n.startswith("speed-"))
    towed = sorted((m["speed"], m["mean_drag_ratio"]) for n, m in rows if n.startswith("towed-speed-"))
    fig, ax = plt.subplots(figsize=(7.0, 4.2), dpi=110)
    ax.plot(*zip(*gear), "o-", label="gear (strut, 13.6 t share)")
    cut = [(m["speed"], m["mean_drag_ratio"]) for n, m in rows if n.startswith("speed-") and m["status"] != "completed"]
    if cut:
        ax.plot(*zip(*cut), "x", color="red", ms=10, label="run stopped early")
    ax.plot(*zip(*towed), "s--", label="towed wheel, P = 9300 lbf")
    ax.axvline(c_r, color="gray", ls=":", label=f"Rayleigh speed {c_r:.1f} m/s")
    ax.axvline(c_s, color="k", ls=":", label=f"shear wave speed {c_s:.1f} m/s")
    ax.set_xlabel("speed (m/s)")
    ax.set_ylabel("mean drag ratio (-)")
    ax.set_title("Soil A, 10 ft/s sink rate")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figdir / "gear-speed.png")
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
    table([(n, by[n]) for n in ("soil-a", "soil-b", "soil-c") if n in by], "soil")
    table([(n, by[n]) for n in ("lift-0.7", "lift-0.85", "soil-a") if n in by], "lift factor (soil A)")
    table([(n, by[n]) for n in ("sink-1", "sink-2", "soil-a") if n in by], "sink rate (soil A)")
    table([(n, by[n]) for n in ("inertia-10", "soil-a", "inertia-60") if n in by], "tire inertia (soil A)")
    table([(n, by[n]) for n in ("radius-20", "soil-a", "radius-26", "radius-30") if n in by], "tire radius (soil A)")
    table(sorted(((n, m) for n, m in rows if "speed-" in n), key=lambda r: (r[0].startswith("towed"), r[1]["speed"])),
          "speed sweep (soil A)")
    s = json.loads((study / "soil-a" / "summary.json").read_text())
    c_s = s["derived"]["c_s"]
    c_r = rayleigh_speed(c_s, s["inputs"]["soil"]["poisson"])
    print(f"soil A: c_s = {c_s:.2f} m/s, c_R = {c_r:.2f} m/s, c_d = {s['derived']['c_d']:.1f} m/s")
    worst = max(m["energy_balance_error"] for _, m in rows)
    print(f"largest energy balance error of the study: {worst:.2g}; runs not completed: "
          + ", ".join(n for n, m in rows if m["status"] != "completed") or "none")
    histories(study, figdir)
    speed_sweep(rows, figdir, c_s, c_r)


if __name__ == "__main__":
    main()
