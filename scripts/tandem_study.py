#!/usr/bin/python3
"""The tandem study of docs/tandem.md: two main-gear tires of a 707-class aircraft in tandem at the
assumed bogie wheelbase of 1.42 m, each on its own oleo strut with a tire's share of the aircraft
(scenarios/tandem-gear-367-80.toml), landing on soils A, B and C; against one tire that carries the
pair's share on the two struts in parallel (sprung mass, piston area, air volume and orifice area
doubled: the same gear, one tire instead of two).

Usage: /usr/bin/python3 scripts/tandem_study.py WHEELSOIL STUDY_DIR FIGURE_DIR

Runs `WHEELSOIL run` of each case into STUDY_DIR (replaced) and prints a Markdown table per soil:
for each wheel its mean drag ratio and filtered peak load factor (summary.json results,
docs/model.md 10.1), its peak sinkage (mm, from the initial surface), its residual depression
behind it (mm, results.rut_depth: the stretch it left since its touch-down), and the depression
after both (mm): the mean settlement of surface.csv over the stretch both tires have passed, from
the front tire's touch-down point plus one contact length to the end of the rear tire's stretch;
for the single tire, its own. Draws FIGURE_DIR/tandem-sinkage.png (sinkage against time, soil A).
"""
import csv
import json
import pathlib
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
TANDEM = ROOT / "scenarios" / "tandem-gear-367-80.toml"
SINGLE = ROOT / "scenarios" / "landing-gear-367-80.toml"
# Soils A, B, C (Table 6.2 of the thesis; scenarios/thesis/landing-soil-*.toml).
SOILS = (("A", ("soil.E2=1600 psi", "soil.poisson=0.185", "soil.density=1218 kg/m^3", "soil.E2_over_eta1=0.7 1/s")),
         ("B", ("soil.E2=2500 psi", "soil.poisson=0.186", "soil.density=1357 kg/m^3", "soil.E2_over_eta1=0.7 1/s")),
         ("C", ("soil.E2=4800 psi", "soil.poisson=0.187", "soil.density=1475 kg/m^3", "soil.E2_over_eta1=0.8 1/s")))
# One tire with the pair's share on the two struts in parallel, on the tandem's domain (30 ft, so
# that it rolls as far), touching down where the rear tire of the pair does.
PAIR_ON_ONE = ("gear.sprung_mass=27200 kg", "gear.strut.piston_area=0.02308 m^2", "gear.strut.air_volume=14.58 L",
               "gear.strut.orifice_area=382 mm^2", "domain.length=30 ft", "domain.nodes_x=111",
               "solver.end_time=0.12", "output.snapshot_times=[0.02, 0.06, 0.12]")


def run(program, scenario, sets, directory):
    command = [str(program), "run", str(scenario), "-o", str(directory), "--overwrite", "--quiet", "--threads", "1"]
    for s in list(sets) + ["output.figures=false", "output.vtk=false"]:
        command += ["--set", s]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return json.loads((directory / "summary.json").read_text())


def surface(directory):
    return [(float(r["x0"]), float(r["uy"])) for r in csv.DictReader(open(directory / "surface.csv"))]


def mean_settlement(points, x_from, x_to):
    values = [uy for x0, uy in points if x_from <= x0 <= x_to]
    return sum(values) / len(values) if values else float("nan")


def wheel_row(label, results, after_both):
    r = results
    return (f"| {label} | {r['mean_drag_ratio']:.3f} | {r['peak_load_factor_filtered']:.3f} | "
            f"{1e3 * r['peak_sinkage']:.1f} | {1e3 * r['rut_depth']:.1f} | {after_both} |")


def study(program, study_dir, figure_dir):
    if study_dir.exists():
        shutil.rmtree(study_dir)
    study_dir.mkdir(parents=True)
    figure_dir.mkdir(parents=True, exist_ok=True)
    tables, histories = [], {}
    for soil, sets in SOILS:
        pair_dir, one_dir = study_dir / f"tandem-{soil}", study_dir / f"single-{soil}"
        pair = run(program, TANDEM, sets, pair_dir)
        one = run(program, SINGLE, sets + PAIR_ON_ONE, one_dir)
        wheels = pair["results"]["wheels"]
        inputs = {w["name"]: w for w in pair["inputs"]["wheels"]}
        # The stretch both tires passed: from the front one's touch-down plus the contact length
        # the rear one's rut measure leaves out, to the end of the rear one's stretch.
        rear_from, rear_to = wheels["rear"]["rut_stretch"]
        length = rear_from - inputs["rear"]["touchdown_x"]
        both = mean_settlement(surface(pair_dir), inputs["front"]["touchdown_x"] + length, rear_to)
        single = one["results"]
        lines = [f"Soil {soil}: tandem pair at 1.42 m against one tire with the pair's share, to 0.12 s",
                 "",
                 "| tire | mean drag ratio | peak load factor (5 ms) | peak sinkage (mm) | depression behind it (mm) "
                 "| depression after both (mm) |",
                 "|---|---|---|---|---|---|",
                 wheel_row("front of the pair", wheels["front"], "-"),
                 wheel_row("rear of the pair", wheels["rear"], f"{1e3 * both:.1f}"),
                 wheel_row("one tire, the pair's share", single, f"{1e3 * single['rut_depth']:.1f}")]
        tables.append("\n".join(lines))
        histories[soil] = (pair_dir, one_dir)
    draw(histories["A"], figure_dir / "tandem-sinkage.png")
    return "\n\n".join(tables)


def draw(directories, figure):
    pair_dir, one_dir = directories
    rows = list(csv.DictReader(open(pair_dir / "history.csv")))
    one = list(csv.DictReader(open(one_dir / "history.csv")))
    fig, ax = plt.subplots(figsize=(7, 4))
    t = [1e3 * float(r["time"]) for r in rows]
    for name, style in (("front", "-"), ("rear", "--")):
        ax.plot(t, [1e3 * float(r[f"{name}.sinkage"]) for r in rows], style, label=f"{name} tire of the pair")
    ax.plot([1e3 * float(r["time"]) for r in one], [1e3 * float(r["sinkage"]) for r in one], ":",
            label="one tire, the pair's share")
    # Both touch down at t = 0; the rear one reaches the front one's touch-down point after the
    # wheelbase over the speed.
    ax.axvline(1e3 * 1.42 / 42.4, color="grey", lw=0.8)
    ax.text(1e3 * 1.42 / 42.4, 5, " rear tire enters the front one's path", color="grey", fontsize=8)
    ax.set_xlabel("time after touch-down (ms)")
    ax.set_ylabel("sinkage below the initial surface (mm)")
    ax.set_title("Tandem tires landing on soil A (scripts/tandem_study.py)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(figure, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    print(study(pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
