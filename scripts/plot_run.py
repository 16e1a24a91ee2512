#!/usr/bin/python3
"""Draw the standard figures of a wheelsoil run (model.md 8 and 10) and write its report.

Reads the run's own files in RUN_DIR (summary.json, history.csv, contacts.csv, fields.pvd with
fields/*.vtu, probes.csv) and writes RUN_DIR/figures/*.png and RUN_DIR/report.html.

Sample runs:
  /usr/bin/python3 scripts/plot_run.py out/reference
  /usr/bin/python3 scripts/plot_run.py out/b --time 0.03 --exaggeration 20
  wheelsoil plot out/reference --time 0.02          # the same through the program

Figures of a wheel run: drag ratio with its cubic fit, sinkage ratio, wheel velocities, distance,
angular velocity, contact nodes and contact angles versus time; contact forces with stick/slip,
the deformed grid, velocity contour maps and 3-D velocity surfaces at the snapshot nearest the
figure time (--time, else the scenario's output.plot_time, else the snapshot after t = 0 nearest
the middle of the run, so that the soil is moving); energies versus time with the balance
residual of summary.json's terms; probes versus time when probes.csv exists.
A soil-only run (wheel columns NaN) gets the energies, field and probe figures.
A run with several wheels (summary.json inputs.wheels, results.wheels; history.csv columns
NAME.x_w ...; contacts.csv's body column) gets a line per wheel in the time histories, with a
legend naming it, a column or row of panels per wheel in the contact figures, every wheel's circle
in the field figures, the wheels' energies summed per kind, and a key-results, results and
inputs table per wheel in the report (wheels_of lists them); a one-wheel run's are unchanged.
y points down (model.md 1): every x-y plot is drawn with down as down.

The report opens with "What to read first", the measures of model.md 10.1 in the units an
engineer reads (mm, kN, ms), then the run's warnings and the full tables of summary.json with a
unit for every number (SI, 4 significant digits) and, for a null, the reason it is null.
Unless --quiet, a line on stderr names each figure before it is drawn; a --time (or
output.plot_time) outside the run is warned about on stderr and in the report.

Exit status: 0 every figure drawn (those whose files are missing are skipped and listed in the
report), 2 RUN_DIR lacks a readable summary.json or history.csv, 1 a figure failed.
"""

import argparse
import base64
import collections
import html
import json
import math
import pathlib
import struct
import sys
import traceback
import warnings
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.colors import Normalize  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

DPI = 110


class BadInput(Exception):
    """RUN_DIR is not a run directory (exit status 2)."""


class Skip(Exception):
    """A figure that cannot be drawn from this run's files (listed in the report, not an error)."""


# ---------------------------------------------------------------------------------------------
# Reading the run's files


def read_history(path):
    if not path.is_file():
        raise BadInput(f"{path} not found")
    with path.open() as f:
        header = f.readline().strip().split(",")
        has_rows = any(line.strip() for line in f)
    if not header or header[0] != "time":
        raise BadInput(f"{path}: not a wheelsoil history (first column is not 'time')")
    if not has_rows:
        raise BadInput(f"{path}: no rows")
    with warnings.catch_warnings():  # a cut last row (a run killed while writing) is left out
        warnings.simplefilter("ignore")
        try:
            data = np.genfromtxt(path, delimiter=",", skip_header=1, dtype=float, ndmin=2, invalid_raise=False)
        except ValueError as e:
            raise BadInput(f"{path}: {e}") from None
    if data.shape[1] != len(header):
        raise BadInput(f"{path}: {data.shape[1]} columns in the rows, {len(header)} in the header")
    return {name: data[:, k] for k, name in enumerate(header)}


# The columns of contacts.csv that hold words: the node's state and, in a run with several
# wheels, the wheel it touches (its name; the last column).
TEXT_CONTACT_COLUMNS = ("state", "body")


def read_contacts(path):
    """contacts.csv as a dict of arrays ('state' and 'body' as strings), or None when absent or empty."""
    if not path.is_file():
        return None
    rows = [line.strip().split(",") for line in path.read_text().splitlines() if line.strip()]
    if len(rows) < 2:
        return None
    header = rows[0]
    body = []
    for r in rows[1:]:  # rows cut short or unreadable (a run killed while writing) are left out
        try:
            if len(r) == len(header):
                [float(v) for k, v in enumerate(r) if header[k] not in TEXT_CONTACT_COLUMNS]
                body.append(r)
        except ValueError:
            pass
    if not body:
        return None
    out = {}
    for k, name in enumerate(header):
        column = [r[k] for r in body]
        out[name] = np.array(column) if name in TEXT_CONTACT_COLUMNS else np.array(column, dtype=float)
    return out


def read_pvd(path):
    """[(time, vtu path)] of the field collection."""
    root = ET.parse(path).getroot()
    out = []
    for ds in root.iter("DataSet"):
        out.append((float(ds.get("timestep")), path.parent / ds.get("file")))
    return out


def read_vtu(path):
    """Points, cells (quads as an index array) and the point and cell arrays of a VTU file.

    A raw file (output.vtk_encoding = "raw") holds its numbers after the XML, in
    <AppendedData encoding="raw">: each block is a UInt64 byte count and the little-endian
    values, at the offset its DataArray gives, counted from the byte after the "_" mark. The
    bytes make the file as a whole not XML; its head, closed with </VTKFile>, is."""
    data = path.read_bytes()
    appended = b""
    mark = data.find(b"<AppendedData")
    if mark >= 0:
        appended = memoryview(data)[data.index(b"_", data.index(b">", mark)) + 1:]
        data = data[:mark] + b"</VTKFile>\n"
    piece = ET.fromstring(data).find("./UnstructuredGrid/Piece")
    dtypes = {"Float64": "<f8", "Int32": "<i4", "Int64": "<i8", "UInt8": "u1"}

    def array(node):
        if node.get("format") == "appended":
            offset = int(node.get("offset"))
            count = struct.unpack_from("<Q", appended, offset)[0]
            dtype = np.dtype(dtypes[node.get("type")])
            values = np.frombuffer(appended, dtype=dtype, count=count // dtype.itemsize, offset=offset + 8).astype(float)
        elif node.get("format") == "binary":
            # base64 of the UInt64 byte count and the little-endian values (VTK XML 1.0)
            raw = base64.b64decode("".join(node.text.split()))
            count = struct.unpack("<Q", raw[:8])[0]
            values = np.frombuffer(raw[8:8 + count], dtype=dtypes[node.get("type")]).astype(float)
        else:
            values = np.array(node.text.split(), dtype=float)
        ncomp = int(node.get("NumberOfComponents", "1"))
        return values.reshape(-1, ncomp) if ncomp > 1 else values

    points = array(piece.find("./Points/DataArray"))
    cells = {a.get("Name"): array(a) for a in piece.find("./Cells")}
    offsets = cells["offsets"].astype(int)
    connectivity = cells["connectivity"].astype(int)
    starts = np.concatenate(([0], offsets[:-1]))
    polys = [connectivity[s:e] for s, e in zip(starts, offsets)]
    point_data = {a.get("Name"): array(a) for a in piece.find("./PointData") or []}
    cell_data = {a.get("Name"): array(a) for a in piece.find("./CellData") or []}
    return {"points": points, "cells": polys, "point": point_data, "cell": cell_data}


def finite(a):
    return a[np.isfinite(a)]


# One wheel of a run: its name, the prefix of its history.csv columns ("" for the one wheel of a
# run with a single [wheel] table, "NAME." in a run with several), its summary.json inputs
# (inputs.wheel, or its entry of inputs.wheels) and its results (the top of summary.json results,
# or results.wheels.NAME).
Wheel = collections.namedtuple("Wheel", "name prefix inputs results")


def wheels_of(summary):
    """[Wheel(name, prefix, inputs, results)] of the run, in the order of inputs.wheels; a run with
    the single [wheel] table (no inputs.wheels) has one, [("wheel", "", inputs["wheel"], results)]."""
    inputs = summary.get("inputs") if isinstance(summary.get("inputs"), dict) else {}
    results = summary.get("results") if isinstance(summary.get("results"), dict) else {}
    listed = inputs.get("wheels")
    if not isinstance(listed, list) or not listed:
        wheel = inputs.get("wheel") if isinstance(inputs.get("wheel"), dict) else {}
        return [Wheel("wheel", "", wheel, results)]
    per_wheel = results.get("wheels") if isinstance(results.get("wheels"), dict) else {}
    out = []
    for k, entry in enumerate(listed):
        entry = entry if isinstance(entry, dict) else {}
        name = str(entry.get("name", f"wheel{k + 1}"))
        mine = per_wheel.get(name)
        out.append(Wheel(name, f"{name}.", entry, mine if isinstance(mine, dict) else {}))
    return out


def gear_inputs(summary, wheel):
    """The landing gear of a wheel (wheel.motion = "gear"): its "gear" entry in a run with several
    wheels, inputs.gear in a one-wheel run; {} without one."""
    gear = wheel.inputs.get("gear") if wheel.prefix else summary.get("inputs", {}).get("gear")
    return gear if isinstance(gear, dict) else {}


def has_wheel(hist, prefix=""):
    return prefix + "x_w" in hist and np.isfinite(hist[prefix + "x_w"]).any()


def interp_history(hist, name, t):
    good = np.isfinite(hist[name])
    if not good.any():
        return math.nan
    return float(np.interp(t, hist["time"][good], hist[name][good]))


def wheel_radius(wheel):
    try:
        return float(wheel.inputs["radius"])
    except (KeyError, TypeError, ValueError):
        return None


# ---------------------------------------------------------------------------------------------
# Figures. Each returns the caption; raises Skip when the run lacks what it needs.


class Run:
    def __init__(self, directory, requested_time, exaggeration):
        self.dir = directory
        self.figdir = directory / "figures"
        try:
            self.summary = json.loads((directory / "summary.json").read_text())
        except FileNotFoundError:
            raise BadInput(f"{directory / 'summary.json'} not found") from None
        except (json.JSONDecodeError, UnicodeDecodeError) as e:
            raise BadInput(f"{directory / 'summary.json'}: not valid JSON ({e})") from None
        if not isinstance(self.summary, dict):
            raise BadInput(f"{directory / 'summary.json'}: not a JSON object")
        self.hist = read_history(directory / "history.csv")
        self.t = self.hist["time"]
        self.wheels = wheels_of(self.summary)
        # A run with several wheels ([[wheels]]): its figures name each wheel (legends, panels,
        # captions); a one-wheel run's are those of a single [wheel] table.
        self.named = any(w.prefix for w in self.wheels)
        self.present = [w for w in self.wheels if has_wheel(self.hist, w.prefix)]  # wheels with columns
        self.wheel = bool(self.present)
        self.requested_time = requested_time
        self.exaggeration = exaggeration
        self._contacts = None
        self._snapshot = None
        self._figure_time = None

    # -- shared helpers ------------------------------------------------------------------------
    def require_wheel(self):
        if not self.wheel:
            raise Skip("soil-only run: no wheel")

    def column(self, wheel, name):
        """The history.csv column `name` (x_w, drag_ratio ...) of a wheel."""
        return self.hist[wheel.prefix + name]

    @staticmethod
    def colour(k):
        """The colour of the k-th wheel in the figures of a run with several wheels."""
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        return colours[k % len(colours)]

    def wheel_series(self, parts):
        """The series of time_plot for the wheel quantities parts, [(column, label, style)] of one
        wheel: as they are in a one-wheel run; with several wheels one line per wheel and part,
        a colour per wheel and a line style per part, labelled with the wheel's name."""
        if not self.named:
            return [(self.present[0].prefix + column, label, style) for column, label, style in parts]
        styles = ("-", "--", ":", "-.")
        return [(w.prefix + column, w.name if len(parts) == 1 else f"{w.name}, {label}", styles[j % len(styles)],
                 self.colour(k))
                for k, w in enumerate(self.present) for j, (column, label, _style) in enumerate(parts)]

    def per_wheel(self, phrase):
        """phrase(wheel), a clause, for the one wheel; with several, one per wheel named and joined:
        "0.2 at t = 0.1 s for front, 0.3 at t = 0.1 s for rear"."""
        if not self.named:
            return phrase(self.present[0])
        return ", ".join(f"{phrase(w)} for {w.name}" for w in self.present)

    def contacts(self):
        if self._contacts is None:
            c = read_contacts(self.dir / "contacts.csv")
            if c is None:
                raise Skip("contacts.csv missing or without contact rows")
            self._contacts = c
        return self._contacts

    def snapshot_entries(self):
        """[(time, vtu path)] of the field snapshots that exist; [] without fields.pvd."""
        pvd = self.dir / "fields.pvd"
        return [(t, p) for t, p in read_pvd(pvd) if p.is_file()] if pvd.is_file() else []

    def figure_time(self):
        """(time, phrase): the time whose nearest snapshot the contact-force and field figures show,
        and where it comes from, as a phrase that ends "the snapshot ..." in a sentence ("nearest t =
        0.003 s (requested with --time)", "after t = 0 nearest the middle of the run (t = 0.03 s)").

        --time, else output.plot_time of the scenario (summary.json inputs), else the snapshot
        nearest the middle of the run among those after t = 0: the t = 0 snapshot is the soil at
        rest, which shows an undeformed grid and blank contours."""
        if self._figure_time is None:
            plot_time = self.summary.get("inputs", {}).get("output", {}).get("plot_time")
            if self.requested_time is not None:
                t = self.requested_time
                self._figure_time = (t, f"nearest t = {t:.4g} s (requested with --time)", "--time")
            elif isinstance(plot_time, (int, float)) and not isinstance(plot_time, bool):
                t = float(plot_time)
                self._figure_time = (t, f"nearest t = {t:.4g} s (output.plot_time)", "output.plot_time")
            else:
                middle = 0.5 * float(self.t[-1]) if self.t.size else 0.0
                moving = [t for t, _ in self.snapshot_entries() if t > 0.0]
                t = min(moving, key=lambda t: abs(t - middle)) if moving else middle
                after = "after t = 0 " if moving else ""
                self._figure_time = (t, f"{after}nearest the middle of the run (t = {middle:.4g} s)", None)
        return self._figure_time[:2]

    def figure_time_source(self):
        """What set the figure time, as a user would name it: "--time", "output.plot_time" or None."""
        self.figure_time()
        return self._figure_time[2]

    def snapshot_time(self):
        """The time of the field snapshot nearest to the figure time; None without snapshots."""
        entries = self.snapshot_entries()
        target = self.figure_time()[0]
        return min((t for t, _ in entries), key=lambda t: abs(t - target)) if entries else None

    def time_outside_run(self):
        """A warning, one sentence without its full stop, when the figure time that --time or
        output.plot_time asks for lies after the run's end or before its start; None otherwise."""
        source = self.figure_time_source()
        if source is None or not self.t.size:
            return None
        t = self.figure_time()[0]
        end = self.summary.get("results", {}).get("end_time")
        end = float(end) if isinstance(end, (int, float)) and not isinstance(end, bool) else float(self.t[-1])
        start = float(self.t[0])
        if start <= t <= end:
            return None
        side, edge, edge_t, which = ("after", "end", end, "last") if t > end else ("before", "start", start, "first")
        snap = self.snapshot_time()
        shown = (f"the figures show the {which} snapshot, t = {snap:.4g} s" if snap is not None
                 else f"the figures show the time nearest to it, the run's {edge}")
        return f"{source} {t:.4g} s is {side} the run's {edge} ({edge_t:.4g} s); {shown}"

    def snapshot(self):
        """(time, fields, path) of the field snapshot nearest to the figure time."""
        if self._snapshot is None:
            if not (self.dir / "fields.pvd").is_file():
                raise Skip("fields.pvd missing (output.vtk = false?)")
            entries = self.snapshot_entries()
            if not entries:
                raise Skip("fields.pvd lists no existing .vtu file")
            target = self.figure_time()[0]
            t, p = min(entries, key=lambda e: abs(e[0] - target))
            self._snapshot = (t, read_vtu(p), p)
        return self._snapshot

    def figure_time_text(self):
        """Which snapshot the figures show, a phrase: "nearest t = 0.003 s (requested with --time)",
        "after t = 0 nearest the middle of the run (t = 0.03007 s)"."""
        return self.figure_time()[1]

    def time_plot(self, name, caption, series, ylabel, title, legend=True):
        fig, ax = plt.subplots(figsize=(7.0, 4.2), dpi=DPI)
        for column, label, style, *colour in series:  # a history column's name, or the values themselves
            y = self.hist[column] if isinstance(column, str) else column
            if not np.isfinite(y).any():
                continue
            ax.plot(self.t, y, style, lw=1.2, label=label, **({"color": colour[0]} if colour else {}))
        ax.set_xlabel("time (s)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(alpha=0.3)
        if legend or self.named:  # several wheels: the legend names them
            ax.legend(fontsize=8)
        self.save(fig, name)
        return caption

    def save(self, fig, name):
        fig.tight_layout()
        fig.savefig(self.figdir / name)
        plt.close(fig)

    # -- time histories ------------------------------------------------------------------------
    def fig_drag_ratio(self):
        self.require_wheel()
        t = self.t
        fig, ax = plt.subplots(figsize=(7.0, 4.2), dpi=DPI)
        peaks, fits = [], []
        for k, w in enumerate(self.present):
            d = self.column(w, "drag_ratio")
            good = np.isfinite(d)
            # one wheel: blue with a black fit; several: a colour per wheel, its fit dashed in it
            colour, fit_style = ("tab:blue", "k--") if not self.named else (self.colour(k), "--")
            named = f"{w.name}: " if self.named else ""
            ax.plot(t, d, color=colour, lw=1.0, label=f"{named}drag ratio D/W")
            if good.sum() >= 4:
                c3, c2, c1, c0 = np.polyfit(t[good], d[good], 3)
                tt = np.linspace(t[good].min(), t[good].max(), 200)
                label = (f"{named}cubic fit: c0 + c1 t + c2 t² + c3 t³\n"
                         f"c0 = {c0:.4g}, c1 = {c1:.4g} 1/s\nc2 = {c2:.4g} 1/s², c3 = {c3:.4g} 1/s³")
                ax.plot(tt, np.polyval([c3, c2, c1, c0], tt), fit_style, lw=1.5, label=label,
                        **({"color": colour} if self.named else {}))
                poly = f"{c0:.4g}" + "".join(f" {'-' if c < 0 else '+'} {abs(c):.4g} {p}"
                                             for c, p in ((c1, "t"), (c2, "t²"), (c3, "t³")))
                fits.append((w.name, poly))
            peak = int(np.nanargmax(d))
            peaks.append((w.name, d[peak], t[peak]))
        ax.set_xlabel("time (s)")
        ax.set_ylabel("drag ratio D/W (-)")
        ax.set_title("Drag ratio (horizontal soil force / vertical load)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        self.save(fig, "drag_ratio.png")
        if not self.named:
            (_, peak, t_peak), = peaks
            fit_text = (f" The dashed line is the least-squares cubic fit (6.11) D/W = {fits[0][1]} (t in s)."
                        if fits else "")
            return (f"The drag ratio D/W (horizontal soil force over vertical load) is drawn against time (model.md "
                    f"8, Figs 6.8-6.10); its single-row peak is {peak:.4g} at t = {t_peak:.4g} s. The fluctuations "
                    f"come from stick-slip and from nodes entering and leaving contact.{fit_text}")
        peak_text = ", ".join(f"{v:.4g} at t = {tp:.4g} s for {name}" for name, v, tp in peaks)
        fit_text = (" The dashed lines are the least-squares cubic fits (6.11), t in s: "
                    + "; ".join(f"{name} D/W = {poly}" for name, poly in fits) + "." if fits else "")
        return (f"The drag ratio D/W (horizontal soil force over vertical load) of each wheel is drawn against time "
                f"(model.md 8, Figs 6.8-6.10); the single-row peak is {peak_text}. The fluctuations come from "
                f"stick-slip and from nodes entering and leaving contact.{fit_text}")

    def fig_sinkage_ratio(self):
        self.require_wheel()

        def maximum(w):
            s = self.column(w, "sinkage_ratio")
            peak = int(np.nanargmax(s))
            return f"{s[peak]:.4g} at t = {self.t[peak]:.4g} s"
        return self.time_plot(
            "sinkage_ratio.png",
            f"The sinkage ratio (sinkage over wheel radius) is drawn against time (Fig 6.12); its maximum is "
            f"{self.per_wheel(maximum)}.",
            self.wheel_series([("sinkage_ratio", "sinkage / radius", "-")]), "sinkage ratio (-)", "Sinkage ratio",
            legend=False)

    def fig_velocity(self):
        self.require_wheel()
        return self.time_plot(
            "velocity.png", f"The translational velocity of {'each' if self.named else 'the'} wheel centre is drawn "
            "against time (Fig 6.13): "
            "horizontal v_x and vertical v_y (positive downward)"
            + (", solid and dashed, a colour per wheel." if self.named else "."),
            self.wheel_series([("vx_w", "v_x (forward)", "-"), ("vy_w", "v_y (downward)", "-")]), "velocity (m/s)",
            "Wheel translational velocity")

    def fig_distance(self):
        self.require_wheel()
        fig, ax = plt.subplots(figsize=(7.0, 4.2), dpi=DPI)
        for k, w in enumerate(self.present):
            x = self.column(w, "x_w")
            x0 = finite(x)[0]
            ax.plot(self.t, x - x0, lw=1.2, **({"color": self.colour(k), "label": w.name} if self.named else {}))
        ax.set_xlabel("time (s)")
        ax.set_ylabel("distance travelled x_w - x_w(0) (m)")
        ax.set_title("Distance travelled by the wheel centre")
        ax.grid(alpha=0.3)
        if self.named:
            ax.legend(fontsize=8)
        self.save(fig, "distance.png")

        def travelled(w):
            x = finite(self.column(w, "x_w"))
            return f"{x[-1] - x[0]:.4g} m"
        return (f"The horizontal distance travelled by {'each' if self.named else 'the'} wheel centre since the start "
                f"of the run is drawn against "
                f"time (Fig 6.14); it is {self.per_wheel(travelled)} at the end.")

    def fig_angular_velocity(self):
        self.require_wheel()
        return self.time_plot(
            "angular_velocity.png",
            f"The angular velocity of {'each' if self.named else 'the'} wheel is drawn against time (Fig 6.15); "
            "positive is forward rolling.",
            self.wheel_series([("omega", "omega", "-")]), "angular velocity (rad/s)", "Wheel angular velocity",
            legend=False)

    def fig_contact_nodes(self):
        self.require_wheel()
        # one column of the two panels per wheel
        fig, axes = plt.subplots(2, len(self.present), figsize=(7.0 if not self.named else 5.5 * len(self.present), 6.0),
                                 dpi=DPI, sharex=True, squeeze=False)
        for (a1, a2), w in zip(axes.T, self.present):
            first = np.where(self.column(w, "contact_first") >= 0, self.column(w, "contact_first"), np.nan)
            last = np.where(self.column(w, "contact_last") >= 0, self.column(w, "contact_last"), np.nan)
            a1.step(self.t, first, where="post", label="first (rear) contact node")
            a1.step(self.t, last, where="post", label="last (front) contact node")
            a1.set_ylabel("surface node index i")
            a1.yaxis.set_major_locator(MaxNLocator(integer=True))
            a1.set_title("Contact nodes" if not self.named else f"Contact nodes of {w.name}")
            a1.legend(fontsize=8)
            a1.grid(alpha=0.3)
            a2.step(self.t, self.column(w, "n_contact"), where="post", label="in contact", color="k")
            a2.step(self.t, self.column(w, "n_stick"), where="post", label="stick", color="tab:green")
            a2.step(self.t, self.column(w, "n_slip"), where="post", label="slip", color="tab:red")
            a2.set_ylabel("number of nodes")
            a2.yaxis.set_major_locator(MaxNLocator(integer=True))
            a2.set_xlabel("time (s)")
            a2.legend(fontsize=8)
            a2.grid(alpha=0.3)
        self.save(fig, "contact_nodes.png")
        most = self.per_wheel(lambda w: f"{int(np.nanmax(self.column(w, 'n_contact')))}")
        if self.named:
            return ("The contact nodes of each wheel are drawn against time, one column of panels per wheel (Figs "
                    "6.16-6.18). The top panels show the index of the first and last surface node in contact (the "
                    "contact region moves along the surface as nodes attach and detach); the bottom panels show the "
                    f"number of nodes in contact, sticking and slipping (at most {most}).")
        return ("The contact nodes are drawn against time (Figs 6.16-6.18). The top panel shows the index of the "
                "first and last surface node in contact (the contact region moves along the surface as nodes "
                "attach and detach); the bottom panel shows the number of nodes in contact, sticking and "
                f"slipping (at most {most}).")

    def fig_contact_angles(self):
        self.require_wheel()
        return self.time_plot(
            "contact_angles.png", "The angles theta = atan2(n_y, n_x) of the first and last contact node are drawn "
            "against time (Figs 6.19-6.21): 90 deg is directly below the wheel centre, less than 90 deg ahead of it"
            + ("; solid the first and dashed the last node, a colour per wheel." if self.named else "."),
            self.wheel_series([("angle_first", "first (rear) node", "-"), ("angle_last", "last (front) node", "-")]),
            "contact angle (deg)", "Contact angles")

    def contact_rows(self, c, wheel):
        """The rows of contacts.csv (c) of a wheel: all in a one-wheel run, those whose body is its
        name in a run with several."""
        if not self.named:
            return np.ones(c["time"].shape, dtype=bool)
        if "body" not in c:
            if len(self.wheels) == 1:
                return np.ones(c["time"].shape, dtype=bool)
            raise Skip("contacts.csv has no body column to tell the wheels' rows apart")
        return c["body"] == wheel.name

    def fig_contact_forces(self):
        self.require_wheel()
        c = self.contacts()
        times = np.unique(c["time"])
        t = float(times[np.argmin(np.abs(times - self.figure_time()[0]))])
        rows = len(self.present)
        fig, axes = plt.subplots(rows, 2, figsize=(11.0, 4.2 if not self.named else 0.4 + 3.8 * rows), dpi=DPI,
                                 squeeze=False)
        counts = []
        for (left, right), w in zip(axes, self.present):
            sel = (c["time"] == t) & self.contact_rows(c, w)
            order = np.argsort(c["node"][sel])
            pick = {k: v[sel][order] for k, v in c.items()}
            stick = pick["state"] == "stick"
            slip = ~stick
            counts.append((w.name, int(stick.sum()), int(slip.sum())))
            x_w = interp_history(self.hist, w.prefix + "x_w", t)
            for ax, xs, xlabel in ((left, pick["angle"], "contact angle theta (deg)"),
                                   (right, pick["x"] - x_w, "x - x_w: position relative to the wheel centre (m)")):
                for key, color, name in (("normal_ratio", "tab:blue", "normal"),
                                         ("tangential_ratio", "tab:red", "tangential")):
                    ax.plot(xs, pick[key], "-", color=color, lw=0.8, alpha=0.6)
                    ax.plot(xs[stick], pick[key][stick], "o", color=color, ms=6)
                    ax.plot(xs[slip], pick[key][slip], "^", mfc="white", color=color, ms=7)
                ax.axhline(0.0, color="k", lw=0.5)
                ax.set_xlabel(xlabel)
                ax.set_ylabel("nodal force / vertical load (-)")
                ax.grid(alpha=0.3)
                if self.named:
                    ax.set_title(w.name if sel.any() else f"{w.name}: not in contact at t = {t:.4g} s")
            left.axvline(90.0, color="grey", ls=":", lw=1)
            left.invert_xaxis()  # front (small angles) to the right, as in x
            right.axvline(0.0, color="grey", ls=":", lw=1)
        handles = [Line2D([], [], color="tab:blue", label="normal force ratio"),
                   Line2D([], [], color="tab:red", label="tangential force ratio"),
                   Line2D([], [], ls="", marker="o", color="k", label="stick"),
                   Line2D([], [], ls="", marker="^", mfc="white", color="k", label="slip")]
        fig.suptitle(f"Contact force distribution at t = {t:.4g} s")
        fig.tight_layout(rect=(0, 0.07 if not self.named else 0.3 / (0.4 + 3.8 * rows), 1, 1))
        fig.legend(handles=handles, fontsize=8, ncol=4, loc="lower center")
        fig.savefig(self.figdir / "contact_forces.png")
        plt.close(fig)
        if self.named:
            nodes = "; ".join(f"{name}: {n_stick} nodes stick and {n_slip} slip" if n_stick + n_slip else
                              f"{name}: not in contact at that time" for name, n_stick, n_slip in counts)
            tail = f"a row of panels per wheel; filled circles stick and open triangles slip. {nodes}."
        else:
            (_, n_stick, n_slip), = counts
            tail = f"filled circles stick and open triangles slip. {n_stick} nodes stick and {n_slip} slip."
        return (f"The contact force distribution (Figs 6.22-6.24) is that at t = {t:.4g} s, the contacts.csv "
                f"time {self.figure_time_text()}. The normal and tangential nodal forces over the "
                "vertical load are drawn against the contact angle (left, with the front to the right) and "
                "against the position relative to the wheel's vertical centre line (right); " + tail)

    # -- fields --------------------------------------------------------------------------------
    def field_geometry(self, fields, factor=1.0):
        initial = fields["point"].get("initial_position")
        disp = fields["point"].get("displacement")
        if initial is not None and disp is not None:
            return initial[:, :2], initial[:, :2] + factor * disp[:, :2]
        pts = fields["points"][:, :2]
        return pts, pts

    def triangulation(self, xy, cells):
        tris = []
        for c in cells:
            for k in range(1, len(c) - 1):
                tris.append((c[0], c[k], c[k + 1]))
        return mtri.Triangulation(xy[:, 0], xy[:, 1], np.array(tris))

    def wheel_at(self, t, wheel):
        """(x_w, y_w, radius) of a wheel at time t, from history.csv and its inputs; None without."""
        if not has_wheel(self.hist, wheel.prefix):
            return None
        r = wheel_radius(wheel)
        if r is None:
            return None
        return interp_history(self.hist, wheel.prefix + "x_w", t), interp_history(self.hist, wheel.prefix + "y_w", t), r

    def wheels_at(self, t):
        """[(wheel, (x_w, y_w, radius))] of the wheels whose position at time t is known."""
        out = []
        for w in self.present:
            at = self.wheel_at(t, w)
            if at is not None and all(map(math.isfinite, at)):
                out.append((w, at))
        return out

    def draw_wheels(self, ax, t, **style):
        """Draws every wheel at time t as its circle and centre, named in a run with several."""
        colour, lw = style.pop("color", "tab:blue"), style.pop("lw", 1.5)
        for w, (xw, yw, r) in self.wheels_at(t):
            ax.add_patch(Circle((xw, yw), r, fill=False, color=colour, lw=lw, **style))
            ax.plot([xw], [yw], "+", color="tab:blue")
            if self.named:
                ax.annotate(w.name, (xw, yw), xytext=(4, -4), textcoords="offset points", color=colour,
                            fontsize=8, ha="left", va="bottom")

    def draw_mesh(self, ax, xy, cells, color, lw):
        # snap=False: Agg would snap the straight edges of undeformed cells to pixels, the
        # slightly deformed ones not, and the grid would look broken where the two meet.
        ax.add_collection(PolyCollection([xy[c] for c in cells], closed=True, facecolors="none",
                                         edgecolors=color, linewidths=lw, snap=False))

    def fig_deformed_grid(self):
        t, fields, path = self.snapshot()
        xy0, xy1 = self.field_geometry(fields, 1.0)
        disp = xy1 - xy0
        umax = float(np.max(np.hypot(disp[:, 0], disp[:, 1]))) if disp.size else 0.0
        depth = float(np.ptp(xy0[:, 1])) or 1.0
        factor = self.exaggeration
        if factor is None:  # auto: the largest displacement drawn as about 4 % of the depth, at least 1
            factor = 1.0
            if umax > 0:
                raw = 0.04 * depth / umax
                if raw > 1:
                    p = 10 ** math.floor(math.log10(raw))
                    factor = max(1.0, max(m * p for m in (1, 2, 5) if m * p <= raw))
        _, xyf = self.field_geometry(fields, factor)
        cells = fields["cells"]
        state = fields["point"].get("contact_state")
        at = self.wheels_at(t)  # [(wheel, (x_w, y_w, r))]
        zoom = bool(at)
        # The whole domain on top; below, the region under each wheel at true scale (one panel per wheel).
        n_zoom = len(at) if zoom else 0
        if n_zoom <= 1:
            fig, axes = plt.subplots(2 if zoom else 1, 1, figsize=(11.0, 8.5 if zoom else 4.6), dpi=DPI, squeeze=False)
            axes = list(axes[:, 0])
        else:
            fig = plt.figure(figsize=(11.0, 8.5), dpi=DPI)
            grid = fig.add_gridspec(2, n_zoom)
            axes = [fig.add_subplot(grid[0, :])] + [fig.add_subplot(grid[1, k]) for k in range(n_zoom)]
        views = [(axes[0], xyf, factor)] + [(ax, xy1, 1.0) for ax in axes[1:]]
        for ax, xy, f in views:
            self.draw_mesh(ax, xy0, cells, color="0.8", lw=0.5)
            self.draw_mesh(ax, xy, cells, color="k", lw=0.6)
            if state is not None:
                for value, color, label in ((1.0, "tab:green", "stick"), (2.0, "tab:red", "slip")):
                    on = state == value
                    if on.any():
                        ax.plot(xy[on, 0], xy[on, 1], "o", color=color, ms=4, label=f"contact node, {label}")
            self.draw_wheels(ax, t, ls="-" if f == 1.0 else "--")
            ax.set_aspect("equal")
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m), down")
            ax.set_title(f"Deformed grid at t = {t:.4g} s, displacements x {f:g}"
                         + ((" (wheels at their true positions, dashed)" if self.named else
                             " (wheel at its true position, dashed)") if f != 1.0 and zoom else ""))
        for ax, (w, (xw, yw, r)) in zip(axes[1:], at):
            ax.set_xlim(xw - 1.5 * r, xw + 1.5 * r)
            ax.set_ylim(min(yw + 0.5 * r, -0.05 * depth), min(float(xy0[:, 1].max()), yw + r + 0.5 * depth))
            ax.set_title(f"Near {w.name} at t = {t:.4g} s, true scale" if self.named else
                         f"Near the wheel at t = {t:.4g} s, true scale")
        ymin = min([float(xyf[:, 1].min())] + [yw - r for _, (_, yw, r) in at])
        axes[0].set_xlim(float(xyf[:, 0].min()) - 0.02 * depth, float(xyf[:, 0].max()) + 0.02 * depth)
        axes[0].set_ylim(ymin - 0.05 * depth, float(xyf[:, 1].max()) + 0.05 * depth)
        for ax in axes:
            ax.invert_yaxis()
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=8, loc="lower right")
        self.save(fig, "deformed_grid.png")
        # "Deformed grid at t = T s (snapshot NAME," is what tests/app/test_figure_truth.cpp reads.
        return (f"Deformed grid at t = {t:.4g} s (snapshot {path.name}, the one "
                f"{self.figure_time_text()}), drawn in black over the initial grid in grey (Figs 6.25-6.27). "
                f"The top panel shows the whole domain with the displacements multiplied by {factor:g}; the "
                f"largest displacement is {umax:.4g} m. "
                + ("" if not zoom else
                   "The bottom panels show the region under each wheel at true scale, with the wheels at their "
                   "positions from history.csv. " if self.named else
                   "The bottom panel shows the region under the wheel at true scale, with the wheel at its "
                   "position from history.csv. ")
                + "Contact nodes are coloured by stick (green) and slip (red).")

    def velocity_components(self, fields):
        v = fields["point"].get("velocity")
        if v is None:
            raise Skip("the field snapshot has no velocity array")
        vx, vy = v[:, 0], v[:, 1]
        return [("v_x", vx), ("v_y", vy), ("|v|", np.hypot(vx, vy))]

    def fig_velocity_contours(self):
        t, fields, path = self.snapshot()
        _, xy = self.field_geometry(fields, 1.0)
        tri = self.triangulation(xy, fields["cells"])
        comps = self.velocity_components(fields)
        fig, axes = plt.subplots(3, 1, figsize=(10.0, 10.0), dpi=DPI)
        for ax, (name, value) in zip(axes, comps):
            if name == "|v|":
                levels = np.linspace(0.0, max(float(value.max()), 1e-12), 21)
                cmap = "viridis"
            else:
                m = max(float(np.abs(value).max()), 1e-12)
                levels = np.linspace(-m, m, 21)
                cmap = "RdBu_r"
            cs = ax.tricontourf(tri, value, levels=levels, cmap=cmap)
            ax.tricontour(tri, value, levels=levels[::2], colors="k", linewidths=0.3)
            fig.colorbar(cs, ax=ax, label=f"{name} (m/s)", shrink=0.9)
            self.draw_wheels(ax, t, color="0.3", lw=1.0)
            ax.set_xlim(float(xy[:, 0].min()), float(xy[:, 0].max()))
            ax.set_ylim(float(xy[:, 1].max()), float(xy[:, 1].min()) - 0.1 * float(np.ptp(xy[:, 1])))
            ax.set_aspect("equal")
            ax.set_ylabel("y (m), down")
            ax.set_title(f"{name} at t = {t:.4g} s" + (" (positive downward)" if name == "v_y" else ""))
        axes[-1].set_xlabel("x (m)")
        self.save(fig, "velocity_contours.png")
        return (f"The soil velocity at t = {t:.4g} s (snapshot {path.name}; Figs 6.28-6.36) is drawn as contour "
                "maps on the deformed grid: horizontal v_x, vertical v_y (positive downward) and the speed |v|.")

    def fig_velocity_surfaces(self):
        t, fields, path = self.snapshot()
        xy0, _ = self.field_geometry(fields, 1.0)
        tri = self.triangulation(xy0, fields["cells"])
        comps = self.velocity_components(fields)
        fig = plt.figure(figsize=(16.5, 5.8), dpi=DPI)
        for k, (name, value) in enumerate(comps):
            ax = fig.add_subplot(1, 3, k + 1, projection="3d")
            m = max(float(np.abs(value).max()), 1e-12)
            norm = Normalize(0.0, m) if name == "|v|" else Normalize(-m, m)
            ax.plot_trisurf(tri, value, cmap="viridis" if name == "|v|" else "RdBu_r", norm=norm, linewidth=0.1,
                            edgecolor="0.3", antialiased=True)
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m), down")
            ax.set_ylim(float(xy0[:, 1].max()), float(xy0[:, 1].min()))
            ax.set_box_aspect((2.0, 1.0, 0.8))
            ax.set_title(f"{name} (m/s) at t = {t:.4g} s", pad=0)
            ax.view_init(elev=30, azim=-60)
        fig.subplots_adjust(left=0.0, right=0.97, bottom=0.02, top=0.93, wspace=0.08)
        fig.savefig(self.figdir / "velocity_surfaces.png")
        plt.close(fig)
        return (f"The soil velocity at t = {t:.4g} s (snapshot {path.name}; Figs 6.28-6.36) is drawn as 3-D "
                "surfaces over the initial grid: v_x, v_y (positive downward) and |v|. The surface y = 0 is at "
                "the back, and depth increases toward the viewer.")

    # -- energies and probes -------------------------------------------------------------------
    def energy_columns(self):
        """{name: values} of history.csv's energy columns, in its order: the kinetic energies ke_*,
        the losses energy_*, strain_energy and work_external. In a run with several wheels the
        wheels' columns of one kind (front.ke_wheel, rear.ke_wheel) are summed into one, named
        with the wheels it sums ("ke_wheel (front + rear)"); a row where every one is NaN stays NaN."""
        def energy(name):
            return name.startswith("ke_") or name.startswith("energy_") or name in ("strain_energy", "work_external")
        order, parts = [], {}  # the names in history.csv's order; a wheel kind at its first column
        for n in self.hist:
            owner = next((w for w in self.wheels if w.prefix and n.startswith(w.prefix)), None)
            kind = n[len(owner.prefix):] if owner else n
            if not energy(kind):
                continue
            if owner is None:
                order.append((n, None))
            else:
                if kind not in parts:
                    order.append((kind, kind))
                parts.setdefault(kind, []).append((owner.name, self.hist[n]))
        out = {}
        for n, kind in order:
            if kind is None:
                out[n] = self.hist[n]
            else:
                stack = np.array([values for _, values in parts[kind]])
                total = np.where(np.isfinite(stack).any(axis=0), np.nansum(stack, axis=0), np.nan)
                out[f"{kind} ({' + '.join(name for name, _ in parts[kind])})"] = total
        return out

    def initial_kinetic_energy(self, names):
        """(KE(0) in J/m, where it comes from): summary.json's, the state before the first step;
        names: energy_columns().

        history.csv's kinetic energies are those after the update that follows each row (model.md
        2.8), so its first row's is not KE(0); it stands in only for a summary without the value."""
        ke0 = self.summary.get("results", {}).get("initial_kinetic_energy")
        if isinstance(ke0, (int, float)) and not isinstance(ke0, bool):
            return float(ke0), "summary.json initial_kinetic_energy"
        row0 = float(sum(np.nan_to_num(names[n][0]) for n in names if n.startswith("ke_")))
        return row0, ("the first row of history.csv (summary.json has no initial_kinetic_energy), after the "
                      "first update, so the residual is off by the work of that update")

    def fig_energy(self):
        # The energy columns of whatever parts the run has, the terms of the summary's balance
        # (docs/model.md 12): supplied, work_external (+ KE(0)); accounted, the kinetic energies
        # ke_*, strain_energy and the losses energy_* (those of several wheels summed per kind).
        h = self.energy_columns()
        names = list(h)
        present = [n for n in names if np.isfinite(h[n]).any()]
        if not present:
            raise Skip("history.csv has no energy columns")
        fig, ax = plt.subplots(figsize=(8.0, 4.8), dpi=DPI)
        for n in present:
            if np.nanmax(np.abs(h[n])) == 0.0:
                continue
            ax.plot(self.t, h[n], lw=1.2, label=n)
        extra = ""
        if "work_external" in h and any(n.startswith("ke_") for n in names):
            ke0, ke0_source = self.initial_kinetic_energy(h)
            supplied = ke0 + np.nan_to_num(h["work_external"])
            accounted = sum(np.nan_to_num(h[n]) for n in names if n != "work_external")
            residual = supplied - accounted
            ax.plot(self.t, residual, "k--", lw=1.0, label="supplied - accounted")
            worst = float(np.max(np.abs(residual)))
            relative = (f", {worst / abs(supplied[-1]):.4g} of the energy supplied by the end "
                        f"({supplied[-1]:.4g} J/m)") if supplied[-1] != 0.0 else ""
            # "max |supplied - accounted| = W J/m, R of" is what tests/app/test_figure_truth.cpp reads.
            extra = (" The dashed line is the balance residual, supplied (KE(0) + work_external) less accounted "
                     f"(kinetic + strain + losses), with KE(0) = {ke0:.4g} J/m from {ke0_source}; it is "
                     f"{residual[-1]:.4g} J/m at the end, and the balance residual max |supplied - accounted| = "
                     f"{worst:.4g} J/m{relative}.")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("energy per unit width (J/m)")
        ax.set_title("Energies (cumulative from t = 0)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
        self.save(fig, "energy.png")
        err = self.summary.get("results", {}).get("energy_balance_error")
        err_text = (f" The summary's energy_balance_error is {err:.4g}." if isinstance(err, (int, float))
                    and not isinstance(err, bool) else "")
        wheels = (" The wheels' columns of one kind (" + ", ".join(f"{w.prefix}ke_wheel" for w in self.wheels)
                  + ", ...) are summed into one line, named with the wheels it sums.") if self.named else ""
        return ("The energies per unit width are drawn against time (history.csv; terms that stay zero are left "
                f"out): the kinetic energy of soil and {'wheels' if self.named else 'wheel'}, the strain energy "
                "(stored plus viscous), the work of "
                "the external forces and the energy absorbed by the transmitting boundaries, damping, friction, "
                "first-contact impacts and hour-glass control." + wheels + extra + err_text)

    def fig_probes(self):
        path = self.dir / "probes.csv"
        if not path.is_file():
            raise Skip("no probes.csv (no output.probes given)")
        data = np.genfromtxt(path, delimiter=",", names=True, ndmin=1)
        if data.size == 0:
            raise Skip("probes.csv has no rows")
        ids = np.unique(data["probe"]).astype(int)
        fig, axes = plt.subplots(3, 1, figsize=(8.0, 8.5), dpi=DPI, sharex=True)
        colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        for k, pid in enumerate(ids):
            d = data[data["probe"] == pid]
            col = colors[k % len(colors)]
            tag = f"probe {pid} ({d['x'][0]:g}, {d['y'][0]:g})"
            axes[0].plot(d["time"], d["uy"], "-", color=col, label=f"{tag} u_y")
            axes[0].plot(d["time"], d["ux"], "--", color=col, label=f"{tag} u_x")
            axes[1].plot(d["time"], d["vy"], "-", color=col, label=f"{tag} v_y")
            axes[1].plot(d["time"], d["vx"], "--", color=col, label=f"{tag} v_x")
            axes[2].plot(d["time"], d["syy"], "-", color=col, label=f"{tag} s_yy")
            axes[2].plot(d["time"], d["sxx"], "--", color=col, label=f"{tag} s_xx")
            axes[2].plot(d["time"], d["sxy"], ":", color=col, label=f"{tag} s_xy")
        for ax, label in zip(axes, ("displacement (m)", "velocity (m/s)", "stress (Pa)")):
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=6, ncol=2)
        axes[-1].set_xlabel("time (s)")
        axes[0].set_title("Probes")
        self.save(fig, "probes.png")
        return (f"The probes of probes.csv, {len(ids)} gauge(s) at their initial positions, are drawn against "
                "time: the nearest node's displacement and velocity (solid y, dashed x; y positive downward) and "
                "the containing element's stress (solid s_yy, dashed s_xx, dotted s_xy; tension positive).")


    # -- landing gear (wheel.motion = "gear", model.md 5.5) --------------------------------------
    def gear_wheels(self):
        """The wheels on a landing gear (their strut columns in history.csv); Skip without one."""
        wheels = [w for w in self.wheels if w.prefix + "strut_stroke" in self.hist]
        if not wheels:
            raise Skip("not a landing-gear run (wheel.motion = \"gear\")")
        return wheels

    def gear_weights(self, wheel):
        """Weight of the tire's share (sprung + wheel), of the sprung mass, N; and the tire width, m."""
        inputs = self.summary.get("inputs", {})
        g = inputs.get("solver", {}).get("gravity", 9.81)
        sprung = gear_inputs(self.summary, wheel).get("sprung_mass", float("nan"))
        return (sprung + wheel.inputs.get("mass", 0.0)) * g, sprung * g, wheel.inputs.get("width", float("nan"))

    def fig_strut(self):
        wheels = self.gear_wheels()
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.0, 6.0), dpi=DPI, sharex=True)
        peaks = []
        for k, w in enumerate(wheels):
            stroke, force = self.column(w, "strut_stroke"), self.column(w, "strut_force")
            if self.named:
                a1.plot(self.t, 1000.0 * stroke, lw=1.2, color=self.colour(k), label=w.name)
                a2.plot(self.t, force / 1000.0, lw=1.2, color=self.colour(k), label=w.name)
            else:
                a1.plot(self.t, 1000.0 * stroke, lw=1.2)
                a2.plot(self.t, force / 1000.0, lw=1.2, color="tab:red")
            i, j = int(np.nanargmax(stroke)), int(np.nanargmax(force))
            peaks.append((w.name, stroke[i], self.t[i], force[j], self.t[j]))
        a1.set_ylabel("stroke (mm)")
        a1.set_title("Strut stroke (compression positive) and strut force")
        a2.set_ylabel("strut force (kN)")
        a2.set_xlabel("time (s)")
        for a in (a1, a2):
            a.grid(alpha=0.3)
            if self.named:
                a.legend(fontsize=8)
        self.save(fig, "strut.png")
        if not self.named:
            (_, stroke, t_stroke, force, t_force), = peaks
            return (f"The strut stroke and force of the tire's share (model.md 5.5) are drawn against time: the peak "
                    f"stroke is {1000 * stroke:.4g} mm at t = {t_stroke:.4g} s and the peak force "
                    f"{force / 1000:.4g} kN at t = {t_force:.4g} s. The strut is locked (stroke at or below 0) "
                    "until its force exceeds the preload A_a p_0.")
        each = "; ".join(f"{name}, a peak stroke of {1000 * stroke:.4g} mm at t = {t_stroke:.4g} s and a peak force "
                         f"of {force / 1000:.4g} kN at t = {t_force:.4g} s"
                         for name, stroke, t_stroke, force, t_force in peaks)
        return (f"The strut stroke and force of each tire's share (model.md 5.5) are drawn against time: {each}."
                " A strut is locked (stroke at or below 0) until its force exceeds the preload A_a p_0.")

    def fig_load_factor(self):
        wheels = self.gear_wheels()
        series, peaks = [], []
        for k, w in enumerate(wheels):
            share, sprung, width = self.gear_weights(w)
            ground = self.column(w, "vertical_force") * width / share
            strut = self.column(w, "strut_force") / sprung
            if self.named:
                series += [(ground, f"{w.name}, ground reaction / weight of the share", "-", self.colour(k)),
                           (strut, f"{w.name}, strut force / sprung weight", "--", self.colour(k))]
            else:
                series += [(ground, "ground reaction / weight of the share", "-"),
                           (strut, "strut force / sprung weight", "--")]
            peaks.append((w.name, share, np.nanmax(ground), np.nanmax(strut)))
        if not self.named:
            (_, share, ground_peak, strut_peak), = peaks
            caption = (f"Two load factors are drawn against time: the soil's vertical force on the tire over the "
                       f"weight of its share ((m_s + m_w) g = {share / 1000:.4g} kN), with a peak of "
                       f"{ground_peak:.4g}, and the strut force over the sprung weight, with a peak of "
                       f"{strut_peak:.4g}.")
        else:
            each = "; ".join(f"{name}, a share of {share / 1000:.4g} kN, peaks {ground_peak:.4g} and {strut_peak:.4g}"
                             for name, share, ground_peak, strut_peak in peaks)
            caption = ("Two load factors of each tire on a gear are drawn against time: the soil's vertical force on "
                       "the tire over the weight of its share ((m_s + m_w) g), solid, and the strut force over the "
                       f"sprung weight, dashed: {each}.")
        return self.time_plot("load_factor.png", caption, series, "load factor (-)", "Load factor")


FIGURES = [
    ("drag_ratio.png", "Drag ratio", Run.fig_drag_ratio),
    ("sinkage_ratio.png", "Sinkage ratio", Run.fig_sinkage_ratio),
    ("velocity.png", "Wheel translational velocity", Run.fig_velocity),
    ("distance.png", "Distance travelled", Run.fig_distance),
    ("angular_velocity.png", "Angular velocity", Run.fig_angular_velocity),
    ("contact_nodes.png", "Contact nodes", Run.fig_contact_nodes),
    ("contact_angles.png", "Contact angles", Run.fig_contact_angles),
    ("contact_forces.png", "Contact force distribution", Run.fig_contact_forces),
    ("deformed_grid.png", "Deformed grid", Run.fig_deformed_grid),
    ("velocity_contours.png", "Velocity contour maps", Run.fig_velocity_contours),
    ("velocity_surfaces.png", "Velocity surfaces", Run.fig_velocity_surfaces),
    ("energy.png", "Energies", Run.fig_energy),
    ("strut.png", "Strut stroke and force", Run.fig_strut),
    ("load_factor.png", "Load factor", Run.fig_load_factor),
    ("probes.png", "Probes", Run.fig_probes),
]


# ---------------------------------------------------------------------------------------------
# Report


# Numbers, one rule for every table of the report: a float gets 4 significant digits (Python's
# %.4g: 0.4763, 5516, and exponent form from 1e4 up and below 1e-4, e.g. 1.103e+07 Pa,
# 0.0001854 s); a whole number is printed exactly, as an integer: a JSON integer (555 steps,
# 10000000 max_steps) or a float without a fraction below 1e6 in magnitude (13600 kg, 3 m).
# The values are SI, as summary.json has them; only "What to read first" scales to mm, kN and ms,
# and shows its 4 significant figures with their trailing zeros (182.0 kN).
def fmt(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if math.isfinite(value) and value.is_integer() and abs(value) < 1e6:
            return str(int(value))
        return f"{value:.4g}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(fmt(v) for v in value) + "]"
    return str(value)


def sig4(value):
    """value with 4 significant figures, trailing zeros kept: 182.0, 0.4763, 62.94."""
    return f"{value:#.4g}".rstrip(".")


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def flatten(d, prefix=""):
    out = []
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.extend(flatten(v, key + "."))
        else:
            out.append((key, v))
    return out


# The unit of every number of the summary, by its key in the report's tables (results and
# derived without their section, inputs as section.key, run without "run."). "-": dimensionless;
# "count": a number of things; words and booleans have none. A number whose key is not here is
# shown with unit "?" (unit_of), so that a new key without its unit shows.
UNITS = {
    # results
    "steps": "count", "end_time": "s", "peak_drag_ratio": "-", "t_peak_drag": "s", "peak_sinkage_ratio": "-",
    "t_peak_sinkage": "s", "max_contact_nodes": "count", "final.time": "s", "final.x_w": "m", "final.y_w": "m",
    "final.vx_w": "m/s", "final.vy_w": "m/s", "final.omega": "rad/s", "final.sinkage_ratio": "-",
    "final.drag_ratio": "-", "initial_kinetic_energy": "J/m", "energy_balance_error": "-",
    "max_strain_energy": "J/m", "max_stored_elastic_energy": "J/m", "hourglass_energy_ratio": "-",
    "hourglass_work_ratio": "-", "hourglass_stored_ratio": "-", "hourglass_stored_fraction": "-",
    "rut_depth": "m", "rut_stretch": "m", "unsettled_stick_slip_steps": "count", "shared_contact_nodes": "count", "projection_work": "J/m",
    "min_corner_angle": "deg", "max_corner_angle": "deg", "max_aspect_ratio": "-", "min_scaled_jacobian": "-",
    "bottom_settlement": "m", "bottom_settlement_rate": "m/s", "max_edge_penetration": "m",
    "t_max_edge_penetration": "s", "peak_sinkage": "m", "mean_drag_ratio": "-", "mean_drag_window": "s",
    "peak_drag_ratio_filtered": "-", "t_peak_drag_filtered": "s", "touchdown_impulse": "N s/m",
    "touchdown_impulse_total": "N s", "touchdown_vertical_impulse": "N s/m", "touchdown_vertical_impulse_total": "N s",
    "touchdown_duration": "s", "mean_hourglass_load_share": "-", "peak_hourglass_load_share_filtered": "-",
    "peak_load_factor": "-", "peak_load_factor_filtered": "-", "peak_strut_force": "N",
    "peak_strut_force_filtered": "N", "t_peak_strut_force": "s", "peak_stroke": "m", "t_peak_stroke": "s",
    "spin_up_time": "s",
    # derived
    "dt": "s", "stable_dt": "s", "c_d": "m/s", "c_s": "m/s", "elements": "count", "nodes": "count",
    "soil_mass_per_width": "kg/m", "relaxation_time": "s", "relaxed_modulus": "Pa", "apex_stress": "Pa",
    "initially_yielded_elements": "count", "ale_remaps": "count", "ale_triggered_remaps": "count",
    "ale_returned_to_yield": "count", "ale_max_courant": "-",
    # inputs (model.md 9, docs/scenario.md; angles in rad, as summary.json echoes them)
    "soil.E2": "Pa", "soil.E": "Pa", "soil.poisson": "-", "soil.shear_modulus": "Pa", "soil.E2_over_E1": "-",
    "soil.E2_over_eta1": "1/s", "soil.density": "kg/m³", "soil.damping": "1/s", "soil.k0": "-",
    "soil.unloading_ratio": "-", "soil.cohesion": "Pa", "soil.friction_angle": "rad", "soil.dilation_angle": "rad",
    "soil.tension_cutoff": "Pa", "wheel.radius": "m", "wheel.width": "m", "wheel.mass": "kg",
    "wheel.inertia": "kg m²", "wheel.load": "N", "wheel.torque": "N m", "wheel.speed": "m/s", "wheel.angle": "rad",
    "wheel.omega": "rad/s", "wheel.touchdown_x": "m", "wheel.touchdown_node": "-", "wheel.slip": "-",
    "contact.friction": "-", "contact.adhesion": "Pa", "contact.max_iterations": "count", "contact.rate_A": "Pa",
    "contact.rate_v0": "m/s", "domain.length": "m", "domain.depth": "m", "domain.nodes_x": "count",
    "domain.nodes_y": "count", "domain.refine": "-", "domain.packing_x": "-", "domain.packing_y": "-",
    "boundaries.firm_base_depth": "m", "boundaries.surface_load.pressure": "Pa", "boundaries.surface_load.x_min": "m",
    "boundaries.surface_load.x_max": "m", "boundaries.surface_load.t_start": "s", "boundaries.surface_load.t_end": "s",
    "solver.beta": "-", "solver.gamma": "-", "solver.safety": "-", "solver.dt": "s", "solver.end_time": "s",
    "solver.max_steps": "count", "solver.gravity": "m/s²", "solver.hourglass_strength": "-",
    "gear.sprung_mass": "kg", "gear.lift_factor": "-", "gear.horizontal_force": "N", "gear.strut.stroke": "m",
    "gear.strut.piston_area": "m²", "gear.strut.air_pressure": "Pa", "gear.strut.air_volume": "m³",
    "gear.strut.polytropic_exponent": "-", "gear.strut.orifice_area": "m²", "gear.strut.discharge_coefficient": "-",
    "gear.strut.oil_density": "kg/m³", "gear.strut.hydraulic_area": "m²", "gear.strut.end_stop_stiffness": "N/m",
    "output.history_every": "count", "output.snapshot_times": "s", "output.snapshot_every": "s",
    "output.plot_time": "s", "output.probes": "m",
    # run
    "wall_seconds": "s", "threads": "count", "element_updates_per_second": "1/s",
}

KEY_INPUTS = [
    "soil.model", "soil.E2", "soil.E", "soil.poisson", "soil.shear_modulus", "soil.E2_over_E1", "soil.E2_over_eta1",
    "soil.density", "soil.damping", "soil.initial_stress", "soil.cohesion", "soil.friction_angle",
    "soil.dilation_angle", "soil.tension_cutoff", "wheel.enabled", "wheel.radius", "wheel.width",
    "wheel.mass", "wheel.inertia", "wheel.load", "wheel.speed", "wheel.angle", "wheel.omega", "wheel.motion",
    "contact.friction", "contact.adhesion", "contact.law", "contact.centripetal", "domain.length", "domain.depth",
    "domain.nodes_x", "domain.nodes_y", "domain.packing_y", "domain.refine", "boundaries.surface", "boundaries.bottom",
    "boundaries.rear", "boundaries.front", "boundaries.transmitting", "boundaries.firm_base_depth",
    "boundaries.surface_load.pressure", "solver.integrator", "solver.safety",
    "solver.dt", "solver.end_time", "solver.kinematics", "solver.hourglass", "solver.mesh_motion", "gear.sprung_mass",
    "gear.lift_factor",
    "gear.strut.stroke", "gear.strut.piston_area", "gear.strut.air_pressure", "gear.strut.air_volume",
    "gear.strut.orifice_area", "output.directory",
]

# Why a result is null (JSON null), from docs/model.md 2.7, 10.1 and 12 and docs/scenario.md.
# rut_depth's own reason is results.rut_depth_missing, when the program gives one.
NULL_REASONS = {
    "rut_depth": "no node in the stretch of surface behind the wheel (too short a roll to leave a rut "
                 "clear of where the wheel came down and where it still presses)",
    "hourglass_energy_ratio": "there is hour-glass energy but no strain energy",
    "hourglass_stored_ratio": "no stored elastic energy in the run",
    "hourglass_work_ratio": "no energy supplied (external work plus KE(0) is zero)",
    "hourglass_stored_fraction": "no hour-glass energy",
    "bottom_settlement_rate": "too few history rows over the last tenth of the run",
    "spin_up_time": "the wheel did not spin up in the run (|slip| stayed at or above 5 %)",
    "mean_drag_ratio": "no vertical load on the wheel over the window",
    "mean_hourglass_load_share": "no vertical soil force on the wheel over the window",
    "touchdown_impulse": "the run ends less than 5 ms after the first contact",
    "touchdown_vertical_impulse": "the wheel still descends at the end of the run",
    "touchdown_duration": "the wheel still descends at the end of the run",
    "final.drag_ratio": "no load on the wheel at the end (in flight)",
}
for _key in ("peak_drag_ratio_filtered", "t_peak_drag_filtered", "peak_hourglass_load_share_filtered",
             "peak_load_factor_filtered", "peak_strut_force_filtered"):
    NULL_REASONS[_key] = "the run is shorter than the 5 ms window of the filter"
NULL_REASONS["touchdown_impulse_total"] = NULL_REASONS["touchdown_impulse"]
NULL_REASONS["touchdown_vertical_impulse_total"] = NULL_REASONS["touchdown_vertical_impulse"]
UNKNOWN_NULL = "not computed in this run"


def null_reason(key, results):
    """Why results' `key` is null, a phrase."""
    if key == "rut_depth" and isinstance(results.get("rut_depth_missing"), str):
        return results["rut_depth_missing"]
    if key.startswith("final.") and key not in NULL_REASONS:
        return "no wheel in this run"
    return NULL_REASONS.get(key, UNKNOWN_NULL)


def unit_of(key, value):
    """The unit of a table value: "" for words, booleans and lists of them, "?" for a number (or a
    null, a number not computed) whose key UNITS does not know."""
    items = value if isinstance(value, (list, tuple)) else [value]
    flat = [v for item in items for v in (item if isinstance(item, (list, tuple)) else [item])]
    if flat and not any(v is None or is_number(v) for v in flat):
        return ""
    return UNITS.get(key, "?")


def value_cell(key, value, results):
    if value is None:
        return f"<td class=\"why\">{html.escape(null_reason(key, results))}</td>"
    return f"<td>{html.escape(fmt(value))}</td>"


def table(rows, caption, results=None):
    """rows: (key, value[, label]); the unit from the key (unit_of), a null's reason from results."""
    body = []
    for key, value, *label in rows:
        name = label[0] if label else key
        unit = "" if value is None else unit_of(key, value)  # a reason has no unit
        body.append(f"<tr><th>{html.escape(name)}</th>{value_cell(key, value, results or {})}"
                    f"<td>{html.escape(unit)}</td></tr>")
    return (f"<table><caption>{html.escape(caption)}</caption>\n<tr><th>quantity</th><th>value</th><th>unit</th></tr>\n"
            + "\n".join(body) + "\n</table>")


# ---------------------------------------------------------------------------------------------
# "What to read first": the measures of model.md 10.1 a user reads before anything else.


def at_time(results, key):
    t = results.get(key)
    return f"at t = {t:.4g} s" if is_number(t) else ""


def number_pair(value):
    """True for a [from, to] pair of numbers (a window, a stretch)."""
    return isinstance(value, list) and len(value) == 2 and all(is_number(v) for v in value)


def mean_drag_detail(results, _inputs):
    w = results.get("mean_drag_window")
    if number_pair(w):
        return f"time mean from t = {w[0]:.4g} s (10 ms after the first contact) to {w[1]:.4g} s"
    return "time mean from 10 ms after the first contact to the end"


def drag_peak_detail(results, _inputs):
    text = at_time(results, "t_peak_drag_filtered")
    if is_number(results.get("peak_drag_ratio")):
        text += f"; the single-row peak is {sig4(results['peak_drag_ratio'])} {at_time(results, 't_peak_drag')}"
    return text.strip("; ")


def rut_label(results):
    kind = results.get("rut_kind")
    if kind == "rut":
        return "Rut depth (permanent: the soil yields)"
    if kind == "residual depression":
        return "Residual depression depth (elastic or viscoelastic soil: recovers with time)"
    return f"{kind.capitalize()} depth" if isinstance(kind, str) and kind else "Rut depth (settlement behind the wheel)"


def rut_detail(results, _inputs):
    s = results.get("rut_stretch")
    if number_pair(s):
        return f"mean settlement of the surface from x0 = {s[0]:.4g} m to {s[1]:.4g} m behind the wheel"
    return "mean settlement of the surface the wheel has left"


def stroke_detail(results, inputs):
    text = at_time(results, "t_peak_stroke")
    usable = inputs.get("gear", {}).get("strut", {}).get("stroke") if isinstance(inputs.get("gear"), dict) else None
    if is_number(usable) and usable > 0:
        text += f"; of {1000 * usable:.4g} mm usable"
    return text


def load_factor_detail(results, _inputs):
    raw = results.get("peak_load_factor")
    return f"soil's vertical force on the tire over the weight of its share; single-row peak {sig4(raw)}" \
        if is_number(raw) else "soil's vertical force on the tire over the weight of its share"


# (label, results key, scale to the unit shown, unit shown, details: a string or f(results, inputs))
KEY_RESULTS = [
    ("Mean drag ratio D/W", "mean_drag_ratio", 1.0, "-", mean_drag_detail),
    ("Peak drag ratio D/W, filtered (5 ms mean)", "peak_drag_ratio_filtered", 1.0, "-", drag_peak_detail),
    ("Peak sinkage", "peak_sinkage", 1000.0, "mm", "lowest point of the wheel below the initial surface"),
    ("Peak sinkage ratio (sinkage / radius)", "peak_sinkage_ratio", 1.0, "-",
     lambda r, _i: at_time(r, "t_peak_sinkage")),
    (rut_label, "rut_depth", 1000.0, "mm", rut_detail),
    ("Peak strut force, filtered (5 ms mean)", "peak_strut_force_filtered", 1e-3, "kN", "the whole strut share"),
    ("Peak strut force, single row", "peak_strut_force", 1e-3, "kN", lambda r, _i: at_time(r, "t_peak_strut_force")),
    ("Peak load factor, filtered (5 ms mean)", "peak_load_factor_filtered", 1.0, "-", load_factor_detail),
    ("Peak strut stroke", "peak_stroke", 1000.0, "mm", stroke_detail),
    ("Spin-up time", "spin_up_time", 1000.0, "ms", "from the first contact to |slip| < 5 %"),
]


def key_result_row(spec, results, inputs, path="results."):
    """A row of "What to read first"; path: where results sit in summary.json ("results.", or
    "results.wheels.NAME." for a wheel of a run with several)."""
    label, key, scale, unit, detail = spec
    value = results[key]
    label = label(results) if callable(label) else label
    detail = detail(results, inputs) if callable(detail) else detail
    if is_number(value):
        cell, unit_cell = f"<td>{html.escape(sig4(scale * value))}</td>", unit
    else:
        cell, unit_cell = value_cell(key, None, results), ""
    return (f"<tr><th>{html.escape(label)}</th>{cell}<td>{html.escape(unit_cell)}</td>"
            f"<td>{html.escape(detail)}</td><td><code>{html.escape(path + key)}</code></td></tr>")


def wheel_inputs_view(summary, wheel):
    """The inputs the details of "What to read first" read for a wheel ({"wheel": ..., "gear": ...},
    as a one-wheel run's summary.json inputs have them): a one-wheel run's own inputs."""
    if not wheel.prefix:
        return summary.get("inputs") if isinstance(summary.get("inputs"), dict) else {}
    return {"wheel": wheel.inputs, "gear": gear_inputs(summary, wheel)}


def key_results_section(summary):
    """The table "What to read first" (its rows those whose key the results have), one per wheel
    in a run with several, or a line for a run without a wheel."""
    tables = []
    head = "<tr><th>quantity</th><th>value</th><th>unit</th><th>details</th><th>summary.json key</th></tr>"
    for wheel in wheels_of(summary):
        results, inputs = wheel.results, wheel_inputs_view(summary, wheel)
        path = f"results.wheels.{wheel.name}." if wheel.prefix else "results."
        rows = [key_result_row(spec, results, inputs, path) for spec in KEY_RESULTS if spec[1] in results]
        if not rows:
            continue
        of = f" of wheel {wheel.name}" if wheel.prefix else ""
        tables.append(f"<table class=\"key\"><caption>Key results{html.escape(of)} (model.md 10.1), "
                      "4 significant figures</caption>\n" + head + "\n" + "\n".join(rows) + "\n</table>"
                      + free_wheel_note(results, inputs, wheel.name if wheel.prefix else None))
    if not tables:
        return ("<p class=\"note\"><b>What to read first:</b> a soil-only run (no wheel) has no drag, sinkage "
                "or rut; its results are the energies, fields and probes below.</p>")
    return "<h2>What to read first</h2>" + "".join(tables)


def free_wheel_note(results, inputs, name=None):
    """A sentence on the speed a free wheel lost (wheel.motion = "free": nothing holds it at speed),
    or "" for any other run or a loss below a tenth; name: the wheel's, in a run with several."""
    wheel = inputs.get("wheel") if isinstance(inputs.get("wheel"), dict) else {}
    final = results.get("final") if isinstance(results.get("final"), dict) else {}
    speed, angle, mass, vx = wheel.get("speed"), wheel.get("angle"), wheel.get("mass"), final.get("vx_w")
    if wheel.get("motion") != "free" or not all(is_number(v) for v in (speed, angle, mass, vx)):
        return ""
    vx0 = speed * math.cos(angle)
    if not vx0 > 0 or vx > 0.9 * vx0:
        return ""
    which = f"free wheel {html.escape(name)}" if name else "free wheel"
    return (f"<p class=\"note\">The {which} lost {100 * (1 - vx / vx0):.0f} % of its forward speed "
            f"({vx0:.4g} to {vx:.4g} m/s): with wheel.motion = \"free\" nothing but its own {mass:.4g} kg holds "
            "it at speed. Spinning it up from rest takes a third of its speed (a sliding disc that starts to roll "
            "keeps 2/3, model.md 5.3) and the soil's drag the rest; an aircraft's tire is held at speed by the "
            "aircraft (wheel.motion = \"gear\" or \"towed\"; docs/reference-landing.md).</p>")


# ---------------------------------------------------------------------------------------------
# The report's parts


STYLE = ("<style>body{font-family:sans-serif;max-width:70em;margin:1em auto;padding:0 1em;color:#222}"
         "table{border-collapse:collapse;margin:0.5em 1em 1em 0;display:inline-table;vertical-align:top}"
         "table.key{display:table}caption{font-weight:bold;text-align:left;padding:0.3em 0}"
         "th,td{border:1px solid #ccc;padding:0.15em 0.5em;text-align:left;font-size:0.9em}"
         "td{font-family:monospace}td.why{font-family:sans-serif;font-style:italic;color:#666;max-width:30em}"
         "figure{margin:1.5em 0}img{max-width:100%;border:1px solid #eee}"
         "figcaption{font-size:0.9em;color:#444;max-width:60em}.skip{color:#a60}.fail{color:#b00}</style>")


def section(summary, name):
    value = summary.get(name)
    return value if isinstance(value, dict) else {}


def run_directory(run):
    """The directory the run wrote (summary.json run.directory), else the one read."""
    written = section(run.summary, "run").get("directory")
    return written if isinstance(written, str) and written else str(run.dir)


def same_directory(a, b):
    try:
        return pathlib.Path(a).resolve() == pathlib.Path(b).resolve()
    except (OSError, RuntimeError):
        return a == b


def intro_html(run):
    s = run.summary
    program = section(s, "program")
    written = run_directory(run)
    moved = "" if same_directory(written, run.dir) else \
        f" (this report was drawn from <code>{html.escape(str(run.dir))}</code>, where it is now)"
    snap = run.snapshot_time()
    when = (f"The contact-force and field figures show the snapshot at t = {snap:.4g} s, the one "
            f"{run.figure_time_text()}." if snap is not None else
            f"The run has no field snapshots; the contact-force figure shows the time {run.figure_time_text()}.")
    outside = run.time_outside_run()
    warn = f" <span class=\"fail\">Warning: {html.escape(outside)}.</span>" if outside else ""
    files = [("history.csv", ""), ("summary.json", ""), ("contacts.csv", ""), ("fields.pvd", " (ParaView)"),
             ("probes.csv", "")]
    links = ", ".join(f"<a href=\"{n}\">{n}</a>{extra}" for n, extra in files
                      if n in ("history.csv", "summary.json") or (run.dir / n).is_file())
    return (f"<p>This is the report of the run written to <code>{html.escape(written)}</code>{moved} by "
            f"{html.escape(str(program.get('name', 'wheelsoil')))} {html.escape(str(program.get('version', '')))}. "
            f"{html.escape(when)}{warn} Its outputs are {links}.</p>")


def warnings_section(summary):
    """The run's warnings (summary.json run.warnings, e.g. the hour-glass energy ratio), or ""."""
    warnings_ = [w for w in section(summary, "run").get("warnings", []) if isinstance(w, str)]
    if not warnings_:
        return ""
    items = "".join(f"<li class=\"fail\">{html.escape(w)}</li>" for w in warnings_)
    return f"<h2>Warnings</h2><ul>{items}</ul>"


def input_rows(run):
    """Key inputs: (key, value, label); output.directory says it is the scenario's default when
    the run wrote elsewhere (-o); a soil-only run has no wheel or contact rows. In a run with
    several wheels the wheels' own inputs are in wheel_input_rows."""
    inputs = dict(flatten(section(run.summary, "inputs")))
    no_wheel = inputs.get("wheel.enabled") is False
    rows = []
    for k in KEY_INPUTS:
        if k not in inputs or (no_wheel and k.startswith(("wheel.", "contact.")) and k != "wheel.enabled"):
            continue  # a soil-only run: the wheel's and its contact's values are not used
        label = k
        if k == "output.directory" and not same_directory(inputs[k], run_directory(run)):
            label = f"{k} (scenario's default; this run wrote {run_directory(run)})"
        rows.append((k, inputs[k], label))
    return rows


def wheel_input_rows(run, wheel):
    """The key inputs of a wheel of a run with several (its inputs.wheels entry, its "gear" as
    gear.*): (key, value, label), the key as a one-wheel run's (wheel.radius, gear.sprung_mass),
    the label without "wheel."."""
    own = {k: v for k, v in wheel.inputs.items() if k not in ("name", "gear")}
    inputs = dict(flatten({"wheel": own, "gear": gear_inputs(run.summary, wheel)}))
    return [(k, inputs[k], k[len("wheel."):] if k.startswith("wheel.") else k)
            for k in KEY_INPUTS if k in inputs and k.startswith(("wheel.", "gear."))]


def run_rows(summary):
    """The run table, its warnings counted (the Warnings section lists them)."""
    rows = []
    for k, v in flatten(section(summary, "run")):
        if k == "warnings" and isinstance(v, list):
            v = f"{len(v)}, listed under Warnings" if v else "none"
        rows.append((k, v))
    return rows


def result_rows(run, results, wheel_present):
    """The rows of a results table: rut_depth_missing is shown as rut_depth's value; a soil-only
    run's wheel state (final.x_w ..., null) is left out, and so are the results of the wheels of
    a run with several (results.wheels: a table of each)."""
    return [(k, v) for k, v in flatten(results)
            if k != "rut_depth_missing" and not k.startswith("wheels.")
            and not (k.startswith("final.") and v is None and not wheel_present)]


def summary_tables(run):
    s = run.summary
    results = section(s, "results")
    named = [w for w in run.wheels if w.prefix]  # the wheels of a run with several
    return [
        "<h2>Summary</h2>",
        table(result_rows(run, results, run.wheel), "Results", results),
        *(table(result_rows(run, w.results, has_wheel(run.hist, w.prefix)), f"Results of wheel {w.name}", w.results)
          for w in named),
        table(flatten(section(s, "derived")), "Derived quantities", results),
        table(input_rows(run), "Key inputs (SI)"),
        *(table(wheel_input_rows(run, w), f"Key inputs of wheel {w.name} (SI)") for w in named),
        table(run_rows(s), "Run"),
    ]


def figures_html(drawn, skipped, failed):
    parts = ["<h2>Figures</h2>"]
    for number, (name, heading, caption) in enumerate(drawn, start=1):
        parts.append(f"<figure id=\"{html.escape(name)}\"><h3>Figure {number}. {html.escape(heading)}</h3>"
                     f"<a href=\"figures/{html.escape(name)}\"><img src=\"figures/{html.escape(name)}\" "
                     f"alt=\"{html.escape(heading)}\"></a><figcaption>{html.escape(caption)}</figcaption></figure>")
    if skipped or failed:
        parts.append("<h2>Figures not drawn</h2><ul>")
        for name, heading, why in skipped:
            parts.append(f"<li class=\"skip\">{html.escape(heading)} ({html.escape(name)}): skipped, {html.escape(why)}</li>")
        for name, heading, why in failed:
            parts.append(f"<li class=\"fail\">{html.escape(heading)} ({html.escape(name)}): failed, {html.escape(why)}</li>")
        parts.append("</ul>")
    return parts


def write_report(run, drawn, skipped, failed):
    s = run.summary
    title = s.get("title") or section(s, "inputs").get("meta", {}).get("title") or run.dir.name
    parts = [
        "<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">",
        f"<title>{html.escape(str(title))}</title>", STYLE, "</head><body>",
        f"<h1>{html.escape(str(title))}</h1>",
        intro_html(run),
        key_results_section(s),
        warnings_section(s),
        *summary_tables(run),
        *figures_html(drawn, skipped, failed),
        "</body></html>",
    ]
    (run.dir / "report.html").write_text("\n".join(p for p in parts if p) + "\n", encoding="utf-8")


# ---------------------------------------------------------------------------------------------


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir", type=pathlib.Path, help="run directory written by `wheelsoil run`")
    parser.add_argument("--time", type=float, default=None,
                        help="time of the contact-force and field figures, s: the nearest snapshot (default: "
                             "output.plot_time, else the snapshot after t = 0 nearest the middle of the run); "
                             "a time outside the run is warned about")
    parser.add_argument("--exaggeration", type=float, default=None,
                        help="displacement factor of the whole-domain deformed grid (default: automatic)")
    parser.add_argument("-q", "--quiet", action="store_true",
                        help="print nothing but warnings and errors (no progress lines)")
    return parser.parse_args(argv)


def draw_figures(run, quiet):
    """Draws FIGURES: (drawn, skipped, failed) lists of (name, heading, caption or why). Unless
    quiet, a line on stderr before each figure says which one is being drawn."""
    drawn, skipped, failed = [], [], []
    for number, (name, heading, method) in enumerate(FIGURES, start=1):
        if not quiet:
            print(f"plot_run.py: drawing {name} ({number} of {len(FIGURES)})", file=sys.stderr, flush=True)
        try:
            drawn.append((name, heading, method(run)))
        except Skip as e:
            skipped.append((name, heading, str(e)))
            (run.figdir / name).unlink(missing_ok=True)  # no stale figure of an earlier plot
        except Exception as e:  # noqa: BLE001 -- one figure's failure must not lose the others
            plt.close("all")
            failed.append((name, heading, f"{type(e).__name__}: {e}"))
            print(f"plot_run.py: warning: {name} failed:\n{traceback.format_exc()}", file=sys.stderr)
    return drawn, skipped, failed


def main(argv=None):
    args = parse_arguments(argv)
    if args.exaggeration is not None and not args.exaggeration > 0:
        print("plot_run.py: error: --exaggeration must be positive", file=sys.stderr)
        return 2
    if args.time is not None and not math.isfinite(args.time):
        print("plot_run.py: error: --time must be a number", file=sys.stderr)
        return 2
    try:
        if not args.run_dir.is_dir():
            raise BadInput(f"{args.run_dir} is not a directory")
        run = Run(args.run_dir, args.time, args.exaggeration)
    except BadInput as e:
        print(f"plot_run.py: error: {args.run_dir} is not a wheelsoil run directory "
              f"(it needs summary.json and history.csv): {e}", file=sys.stderr)
        return 2
    outside = run.time_outside_run()
    if outside:  # a warning: printed with --quiet too
        print(f"plot_run.py: warning: {outside}", file=sys.stderr, flush=True)
    run.figdir.mkdir(exist_ok=True)
    drawn, skipped, failed = draw_figures(run, args.quiet)
    write_report(run, drawn, skipped, failed)
    if not args.quiet:
        print(f"plot_run.py: {len(drawn)} figures in {run.figdir}, report {run.dir / 'report.html'}"
              + (f"; skipped: {', '.join(n for n, _, _ in skipped)}" if skipped else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
