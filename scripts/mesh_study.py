#!/usr/bin/python3
"""Mesh-convergence table of the reference landing: runs refined by domain.refine = k, 2k, 4k, ...

Usage: /usr/bin/python3 scripts/mesh_study.py RUN_DIR...   (coarsest first, each refined 2x)

For each run: the peak sinkage ratio, the windowed mean drag ratio over 0.01-0.06 s (the part of
the run after touch-down, as in docs/reference-landing.md) and the touch-down impulse (the
integral of the drag over the first 5 ms after first contact, N s per unit width), and the
hour-glass energy ratio of the summary (model.md 2.7). For three
successive levels q1, q2, q3 (h, h/2, h/4) the observed order is p = log2((q1 - q2) / (q2 - q3))
and the Richardson estimate of the converged value is q3 + (q3 - q2) / (2^p - 1); a ratio of
differences that is not positive (no monotone convergence yet) gives no order.
Prints a Markdown table.
"""
import json
import math
import pathlib
import sys

import numpy as np


def quantities(run):
    run = pathlib.Path(run)
    h = np.genfromtxt(run / "history.csv", delimiter=",", names=True)
    s = json.loads((run / "summary.json").read_text())
    t, drag, ratio = h["time"], h["drag"], h["drag_ratio"]
    window = (t >= 0.01) & (t <= 0.06)
    mean_drag_ratio = np.trapz(ratio[window], t[window]) / (t[window][-1] - t[window][0])
    contact = np.nonzero(h["n_contact"] > 0)[0]
    t0 = t[contact[0]]
    first = (t >= t0) & (t <= t0 + 0.005)
    impulse = np.trapz(drag[first], t[first])
    return {"elements": s["derived"]["elements"], "peak_sinkage_ratio": float(np.nanmax(h["sinkage_ratio"])),
            "mean_drag_ratio": float(mean_drag_ratio), "impulse": float(impulse),
            "hourglass_energy_ratio": s["results"].get("hourglass_energy_ratio"),
            "end_time": s["results"]["end_time"], "status": s["run"]["status"]}


def order(q):
    if len(q) < 3:
        return None, None
    d1, d2 = q[-3] - q[-2], q[-2] - q[-1]
    if d2 == 0 or d1 / d2 <= 0:
        return None, None
    p = math.log2(d1 / d2)
    return p, q[-1] + (q[-1] - q[-2]) / (2.0**p - 1.0)


def main():
    runs = [quantities(r) for r in sys.argv[1:]]
    names = [("peak_sinkage_ratio", "peak sinkage ratio"), ("mean_drag_ratio", "mean drag ratio 0.01-0.06 s"),
             ("impulse", "touch-down impulse, first 5 ms (N s/m)")]
    print("| quantity | " + " | ".join(f"{r['elements']} el." for r in runs) + " | observed order | extrapolated |")
    print("|---|" + "---|" * (len(runs) + 2))
    for key, label in names:
        q = [r[key] for r in runs]
        p, extrapolated = order(q)
        print(f"| {label} | " + " | ".join(f"{v:.5g}" for v in q) + " | " + (f"{p:.2f}" if p is not None else "-") +
              " | " + (f"{extrapolated:.5g}" if extrapolated is not None else "-") + " |")
    ratios = [r["hourglass_energy_ratio"] for r in runs]
    if all(isinstance(v, (int, float)) for v in ratios):
        print("| hour-glass energy / largest strain energy | " + " | ".join(f"{v:.3g}" for v in ratios) + " | - | - |")
    for r in runs:
        if r["status"] != "completed" or r["end_time"] < 0.06 * (1 - 1e-9):
            print(f"\nnote: a run ended at {r['end_time']:.4g} s ({r['status']})")


if __name__ == "__main__":
    main()
