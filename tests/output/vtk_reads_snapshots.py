#!/usr/bin/python3
"""VTK's own reader of .vtu files (vtkXMLUnstructuredGridReader, the one ParaView uses) reads the
field snapshots of a run, raw (output.vtk_encoding = "raw", the default) and base64, and finds:
  - no error, the grid's points and its quadrilateral cells (VTK_QUAD, 9);
  - the same values in both encodings, bit for bit (both hold the doubles as they are);
  - the values that scripts/plot_run.py reads from the file, bit for bit;
  - physical facts of a snapshot: every point is its initial position plus its displacement (to
    the rounding of one addition, 2 ulp of the coordinate), every cell's pressure is minus the
    mean of its normal stresses (to 1e-12 of the stress magnitude: three additions and a
    division), and the cells, non-inverted, tile the initial domain (their areas add up to
    length x depth at t = 0, to 1e-12: sums of products of coordinates).
Usage: vtk_reads_snapshots.py WHEELSOIL_BINARY   (a CTest test; exit status 0 when every check holds)
"""
import importlib.util
import json
import pathlib
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

ROOT = pathlib.Path(__file__).resolve().parents[2]
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def run(binary, directory, encoding):
    subprocess.run([binary, "run", str(ROOT / "scenarios/thesis/landing-soil-a.toml"), "-q", "-o", str(directory),
                    "--threads", "2", "--set", "solver.end_time=0.004", "--set", "output.snapshot_times=[0.002]",
                    "--set", "output.figures=false", "--set", f"output.vtk_encoding={encoding}"], check=True)
    return sorted((directory / "fields").glob("field_*.vtu"))


def vtk_read(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    check(reader.GetErrorCode() == 0, f"{path}: VTK reader error {reader.GetErrorCode()}")
    grid = reader.GetOutput()
    out = {"points": vtk_to_numpy(grid.GetPoints().GetData()),
           "types": vtk_to_numpy(grid.GetCellTypesArray()),
           "cells": vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)}
    for data in (grid.GetPointData(), grid.GetCellData()):
        for k in range(data.GetNumberOfArrays()):
            out[data.GetArrayName(k)] = vtk_to_numpy(data.GetArray(k))
    return out


def same_bits(a, b):
    a, b = np.ascontiguousarray(a, dtype=np.float64), np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


def main():
    binary = sys.argv[1]
    spec = importlib.util.spec_from_file_location("plot_run", ROOT / "scripts/plot_run.py")
    plot_run = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(plot_run)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        raw_files, base64_files = run(binary, tmp / "raw", "raw"), run(binary, tmp / "base64", "base64")
        domain = json.loads((tmp / "raw/summary.json").read_text())["inputs"]["domain"]
        nodes, cells = domain["nodes_x"] * domain["nodes_y"], (domain["nodes_x"] - 1) * (domain["nodes_y"] - 1)
        check(len(raw_files) == 3 and len(base64_files) == 3, f"snapshots: {raw_files}, {base64_files}")
        check(b"<AppendedData encoding=\"raw\">" in raw_files[0].read_bytes(), "the default is not raw")
        for k, (raw_file, base64_file) in enumerate(zip(raw_files, base64_files)):
            raw, encoded = vtk_read(raw_file), vtk_read(base64_file)
            check(raw["points"].shape == (nodes, 3) and len(raw["types"]) == cells, f"{raw_file.name}: size")
            check(np.all(raw["types"] == 9), f"{raw_file.name}: cells not VTK_QUAD")
            check(sorted(raw) == sorted(encoded), f"{raw_file.name}: arrays {sorted(raw)} {sorted(encoded)}")
            for name in raw:
                check(same_bits(raw[name], encoded.get(name, [])), f"{raw_file.name}: {name} raw != base64")
            ours = plot_run.read_vtu(raw_file)
            check(same_bits(ours["points"], raw["points"]), f"{raw_file.name}: plot_run points")
            for name, values in {**ours["point"], **ours["cell"]}.items():
                check(same_bits(values, raw[name]), f"{raw_file.name}: plot_run {name}")
            moved = raw["initial_position"] + raw["displacement"]
            check(np.all(np.abs(raw["points"] - moved) <= 2 * np.spacing(np.abs(moved) + 1.0)),
                  f"{raw_file.name}: points != initial position + displacement")
            s = raw["stress"]
            check(np.allclose(raw["pressure"], -(s[:, 0] + s[:, 1] + s[:, 2]) / 3, rtol=0,
                              atol=1e-12 * np.abs(s).max()), f"{raw_file.name}: pressure")
            x, y = raw["points"][raw["cells"], 0], raw["points"][raw["cells"], 1]
            areas = 0.5 * np.abs(np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))
            check(np.all(areas > 0), f"{raw_file.name}: degenerate cells")
            if k == 0:
                whole = domain["length"] * domain["depth"]
                check(abs(areas.sum() - whole) <= 1e-12 * whole, f"{raw_file.name}: area {areas.sum()} != {whole}")
    for f in failures:
        print("FAILED:", f)
    print(f"vtk_reads_snapshots: {'all checks hold' if not failures else str(len(failures)) + ' failed'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
