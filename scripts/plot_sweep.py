#!/usr/bin/env python3
"""Comparison figures of a `wheelsoil sweep` directory (model.md 8: effect of the wheel radius on
drag and sinkage, Figs 6.37-6.38).

Usage: /usr/bin/python3 scripts/plot_sweep.py SWEEP_DIR

Reads SWEEP_DIR/sweep.json and each variant's history.csv and writes into SWEEP_DIR:
  sweep_drag_ratio.png     drag ratio vs time of every variant, overlaid
  sweep_sinkage_ratio.png  sinkage ratio vs time of every variant, overlaid
  sweep_peaks.png          peak drag ratio and peak sinkage ratio vs the (first) swept value
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_history(path, columns):
    """Columns of a history.csv as lists of floats (empty lists when the file is missing)."""
    out = {c: [] for c in columns}
    if not os.path.exists(path):
        return out
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            for c in columns:
                try:
                    out[c].append(float(row.get(c, "nan")))
                except ValueError:
                    out[c].append(math.nan)
    return out


def label(variant):
    return ", ".join(f"{k} = {v}" for k, v in variant["values"].items())


def as_number(value):
    if isinstance(value, bool) or value is None:
        return None
    if isinstance(value, (int, float)):
        return float(value)
    return None


def plot_histories(directory, sweep, column, ylabel, filename):
    fig, ax = plt.subplots(figsize=(8, 5))
    drawn = 0
    for v in sweep["variants"]:
        h = read_history(os.path.join(directory, v["directory"], "history.csv"), ["time", column])
        if not h["time"] or all(math.isnan(y) for y in h[column]):
            continue
        ax.plot(h["time"], h[column], lw=1.2, label=label(v))
        drawn += 1
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    if drawn:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no wheel history in the variants", ha="center", transform=ax.transAxes)
    ax.set_title(f"{ylabel} vs time, {len(sweep['variants'])} variants of {os.path.basename(sweep['scenario'])}")
    fig.tight_layout()
    fig.savefig(os.path.join(directory, filename), dpi=120)
    plt.close(fig)


def plot_peaks(directory, sweep):
    axes = sweep["axes"]
    first = axes[0]["key"]
    others = [a["key"] for a in axes[1:]]
    # One line per combination of the other axes; x the first axis's SI value (or its position).
    groups = {}
    for v in sweep["variants"]:
        key = tuple(v["values"][k] for k in others)
        groups.setdefault(key, []).append(v)
    numeric = all(as_number(v["values_si"].get(first)) is not None for v in sweep["variants"])
    categories = axes[0]["values"]
    fig, (ax_d, ax_s) = plt.subplots(1, 2, figsize=(11, 4.5))
    for key, members in groups.items():
        xs, drag, sink = [], [], []
        for v in members:
            r = v.get("results") or {}
            x = as_number(v["values_si"].get(first)) if numeric else categories.index(v["values"][first])
            xs.append(x)
            drag.append(r.get("peak_drag_ratio", math.nan) if r.get("peak_drag_ratio") is not None else math.nan)
            sink.append(r.get("peak_sinkage_ratio", math.nan) if r.get("peak_sinkage_ratio") is not None else math.nan)
        order = sorted(range(len(xs)), key=lambda k: xs[k])
        xs = [xs[k] for k in order]
        drag = [drag[k] for k in order]
        sink = [sink[k] for k in order]
        name = ", ".join(f"{k} = {val}" for k, val in zip(others, key)) or None
        ax_d.plot(xs, drag, "o-", label=name)
        ax_s.plot(xs, sink, "s-", label=name)
    for ax, what in ((ax_d, "peak drag ratio"), (ax_s, "peak sinkage ratio")):
        ax.set_ylabel(what)
        ax.set_xlabel(f"{first} (SI)" if numeric else first)
        if not numeric:
            ax.set_xticks(range(len(categories)))
            ax.set_xticklabels(categories, rotation=20)
        ax.grid(True, alpha=0.3)
        if others:
            ax.legend(fontsize=8)
        ax.set_title(f"{what} vs {first}")
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "sweep_peaks.png"), dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    directory = sys.argv[1]
    with open(os.path.join(directory, "sweep.json")) as f:
        sweep = json.load(f)
    plot_histories(directory, sweep, "drag_ratio", "drag ratio", "sweep_drag_ratio.png")
    plot_histories(directory, sweep, "sinkage_ratio", "sinkage ratio", "sweep_sinkage_ratio.png")
    plot_peaks(directory, sweep)
    print(f"wrote {directory}/sweep_drag_ratio.png, sweep_sinkage_ratio.png, sweep_peaks.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
