#!/usr/bin/python3
"""Draw a grid written by `wheelsoil grid` (DIR/grid.vtu, DIR/grid.json) into DIR/grid.png.

Sample runs:
  /usr/bin/python3 scripts/plot_grid.py out/grid/triangle
  /usr/bin/python3 scripts/plot_grid.py out/grid/circle -o docs/figures/grid-circle.png --title "circular domain"
y points down (model.md 1), so the surface (j = 0) is drawn at the top.
"""
import argparse
import json
import pathlib
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_points(vtu):
    root = ET.parse(vtu).getroot()
    array = root.find("./UnstructuredGrid/Piece/Points/DataArray")
    values = [float(v) for v in array.text.split()]
    return values[0::3], values[1::3]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory", type=pathlib.Path, help="output directory of `wheelsoil grid`")
    parser.add_argument("-o", "--output", type=pathlib.Path, help="PNG file (default DIRECTORY/grid.png)")
    parser.add_argument("--title", help="figure title (default: the grid file's name)")
    args = parser.parse_args()

    report = json.loads((args.directory / "grid.json").read_text())
    x, y = read_points(args.directory / "grid.vtu")
    imax, jmax = report["imax"], report["jmax"]
    row = imax + 1

    fig, ax = plt.subplots(figsize=(5.0, 3.6), dpi=80)
    for j in range(jmax + 1):
        ax.plot(x[j * row:(j + 1) * row], y[j * row:(j + 1) * row], color="k", lw=0.6)
    for i in range(imax + 1):
        ax.plot(x[i::row], y[i::row], color="k", lw=0.6)
    ax.plot(x[0:row], y[0:row], color="tab:brown", lw=1.6)  # the surface, j = 0
    ax.set_aspect("equal")
    ax.invert_yaxis()
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m), down")
    title = args.title or pathlib.Path(report.get("source_file", "grid")).stem
    ax.set_title(
        f"{title}: {imax + 1} x {jmax + 1} nodes, {report['iterations']} iterations\n"
        f"orthogonality deviation mean {report['mean_orthogonality_deviation_deg']:.2f} deg, "
        f"max {report['max_orthogonality_deviation_deg']:.2f} deg",
        fontsize=8,
    )
    ax.tick_params(labelsize=7)
    ax.xaxis.label.set_size(8)
    ax.yaxis.label.set_size(8)
    fig.tight_layout()
    output = args.output or args.directory / "grid.png"
    fig.savefig(output)
    print(f"plot_grid.py: wrote {output}")


if __name__ == "__main__":
    main()
