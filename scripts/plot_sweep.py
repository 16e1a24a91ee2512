#!/usr/bin/env python3
"""Comparison figures of a `wheelsoil sweep` directory (model.md 8: effect of the wheel radius on
drag and sinkage, Figs 6.37-6.38).

Usage: /usr/bin/python3 scripts/plot_sweep.py SWEEP_DIR

Reads SWEEP_DIR/sweep.json and each variant's history.csv and writes into SWEEP_DIR:
  sweep_drag_ratio.png     drag ratio vs time of every variant, overlaid (with named wheels one
                           line NAME.drag_ratio per wheel of every variant)
  sweep_sinkage_ratio.png  sinkage ratio vs time of every variant, overlaid (likewise per wheel)
  sweep_peaks.png          the converged measures vs the first swept value, in its SI unit
                           ("KEY (UNIT)"; categories for words), one line per combination of the
                           other axes and, with named wheels, per wheel:
                             1. mean drag ratio and filtered peak drag ratio
                                (peak_drag_ratio_filtered, 5 ms mean), the raw peak thin dashed;
                             2. peak sinkage ratio;
                             3. hour-glass ratios: hourglass_energy_ratio of the soil and the
                                filtered peak hour-glass load share of the wheel(s), against the
                                usual 10 % limit of explicit FE codes.
A missing or null result (a failed variant) is a gap in the lines.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HOURGLASS_LIMIT = 0.10


def read_history(path, columns):
    """Columns of a history.csv as lists of floats (empty lists when the file is missing)."""
    out = {c: [] for c in columns}
    if not os.path.exists(path):
        return out
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            for c in columns:
                try:
                    out[c].append(float(row.get(c) or "nan"))
                except ValueError:
                    out[c].append(math.nan)
    return out


def label(variant):
    return ", ".join(f"{k} = {v}" for k, v in (variant.get("values") or {}).items()) or variant.get("name", "?")


def as_number(value):
    if isinstance(value, bool) or value is None:
        return None
    if isinstance(value, (int, float)):
        return float(value)
    return None


def number(results, key):
    """results[key] as a float; NaN when missing, null or not a number."""
    if not isinstance(results, dict):
        return math.nan
    x = as_number(results.get(key))
    return math.nan if x is None else x


def sweep_wheel_names(sweep):
    """The named wheels (those of the first variant whose results have them), none for [wheel]."""
    for v in sweep["variants"]:
        wheels = (v.get("results") or {}).get("wheels")
        if isinstance(wheels, dict) and wheels:
            return list(wheels)
    return []


def variant_wheel_names(variant, default):
    wheels = (variant.get("results") or {}).get("wheels")
    return list(wheels) if isinstance(wheels, dict) and wheels else default


def wheel_results(variant, name):
    """The results of wheel `name` (None: the single wheel, the top-level results)."""
    r = variant.get("results") or {}
    if name is None:
        return r
    return ((r.get("wheels") or {}).get(name)) or {}


LINESTYLES = ["-", "--", "-.", ":"]


def plot_histories(directory, sweep, column, ylabel, filename):
    fig, ax = plt.subplots(figsize=(8, 5))
    drawn = 0
    names = sweep_wheel_names(sweep)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, v in enumerate(sweep["variants"]):
        wheels = variant_wheel_names(v, names)
        columns = [f"{w}.{column}" for w in wheels] if wheels else [column]
        h = read_history(os.path.join(directory, v["directory"], "history.csv"), ["time"] + columns)
        for j, (w, c) in enumerate(zip(wheels or [None], columns)):
            if not h["time"] or all(math.isnan(y) for y in h[c]):
                continue
            ax.plot(h["time"], h[c], lw=1.2, color=colours[i % len(colours)],
                    ls=LINESTYLES[j % len(LINESTYLES)], label=label(v) if w is None else f"{label(v)}, {w}")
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


def x_axis(sweep):
    """(x of each variant, x label, category tick labels or None) for the first axis."""
    variants = sweep["variants"]
    axes = sweep.get("axes") or []
    if not axes:
        return list(range(len(variants))), "variant", [v.get("name", "?") for v in variants]
    axis = axes[0]
    first = axis["key"]
    unit = axis.get("unit")
    numeric = ("unit" not in axis or unit is not None) and all(
        as_number((v.get("values_si") or {}).get(first)) is not None for v in variants)
    if numeric:
        xs = [as_number(v["values_si"][first]) for v in variants]
        return xs, f"{first} ({unit})" if unit else first, None
    categories = [str(c) for c in axis.get("values") or []]
    xs = []
    for v in variants:
        value = str((v.get("values") or {}).get(first))
        if value not in categories:
            categories.append(value)
        xs.append(categories.index(value))
    return xs, first, categories


def plot_series(ax, xs, ys, **style):
    """Draws ys vs xs (sorted by x, NaN a gap); False (nothing drawn) when every y is NaN."""
    if all(math.isnan(y) for y in ys):
        return False
    order = sorted(range(len(xs)), key=lambda k: xs[k])
    ax.plot([xs[k] for k in order], [ys[k] for k in order], **style)
    return True


def plot_peaks(directory, sweep):
    axes = sweep.get("axes") or []
    first = axes[0]["key"] if axes else "variant"
    others = [a["key"] for a in axes[1:]]
    xs_all, xlabel, categories = x_axis(sweep)
    # One group per combination of the other axes.
    groups = {}
    for v, x in zip(sweep["variants"], xs_all):
        key = tuple(str((v.get("values") or {}).get(k)) for k in others)
        groups.setdefault(key, []).append((x, v))
    wheels = sweep_wheel_names(sweep) or [None]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    rows = len(groups) * len(wheels) * 3  # legend entries of the drag panel
    fig, (ax_d, ax_s, ax_h) = plt.subplots(1, 3, figsize=(16, 5 + (0.16 * rows if rows > 4 else 0)))
    drawn = {ax_d: 0, ax_s: 0, ax_h: 0}
    series = 0
    for key, members in groups.items():
        group = ", ".join(f"{k} = {val}" for k, val in zip(others, key))
        xs = [x for x, _ in members]
        suffix = f" ({group})" if group else ""
        # The soil's hour-glass energy ratio: one line per group (not per wheel).
        c = colours[series % len(colours)]
        drawn[ax_h] += plot_series(ax_h, xs, [number(v.get("results"), "hourglass_energy_ratio") for _, v in members],
                                   marker="o", ls="-", color=c, label=f"hour-glass energy ratio{suffix}")
        for w in wheels:
            c = colours[series % len(colours)]
            series += 1
            prefix = f"{w}: " if w else ""
            res = [wheel_results(v, w) for _, v in members]
            drawn[ax_d] += plot_series(ax_d, xs, [number(r, "mean_drag_ratio") for r in res], marker="o", ls="-",
                                       color=c, label=f"{prefix}mean drag ratio{suffix}")
            drawn[ax_d] += plot_series(ax_d, xs, [number(r, "peak_drag_ratio_filtered") for r in res], marker="s",
                                       ls="-", color=c, label=f"{prefix}peak drag ratio (filtered){suffix}")
            drawn[ax_d] += plot_series(ax_d, xs, [number(r, "peak_drag_ratio") for r in res], marker=".", ls="--",
                                       lw=0.8, color=c, alpha=0.7, label=f"{prefix}peak (unfiltered){suffix}")
            drawn[ax_s] += plot_series(ax_s, xs, [number(r, "peak_sinkage_ratio") for r in res], marker="s",
                                       ls="-", color=c, label=f"{prefix}peak sinkage ratio{suffix}")
            drawn[ax_h] += plot_series(ax_h, xs, [number(r, "peak_hourglass_load_share_filtered") for r in res],
                                       marker="^", ls="--", color=c,
                                       label=f"{prefix}peak hour-glass load share (filtered){suffix}")
    ax_h.axhline(HOURGLASS_LIMIT, color="red", ls=":", lw=1.2, label="10 % limit")
    for ax, ylabel, title in ((ax_d, "drag ratio D/W", "drag ratio"),
                              (ax_s, "peak sinkage ratio", "peak sinkage ratio"),
                              (ax_h, "hour-glass ratio", "hour-glass ratios")):
        ax.set_ylabel(ylabel)
        ax.set_xlabel(xlabel)
        if categories is not None:
            ax.set_xticks(range(len(categories)))
            ax.set_xticklabels(categories, rotation=20)
        ax.grid(True, alpha=0.3)
        entries = len(ax.get_legend_handles_labels()[1])
        if entries > 4:  # many lines (named wheels, other axes): the legend below the panel
            ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=1)
        elif entries:
            ax.legend(fontsize=7)
        if not drawn[ax]:
            ax.text(0.5, 0.5, "no results in the variants", ha="center", transform=ax.transAxes)
        ax.set_title(f"{title} vs {first}")
    fig.suptitle(f"{len(sweep['variants'])} variants of {os.path.basename(sweep['scenario'])}", fontsize=10)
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
