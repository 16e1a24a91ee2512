#!/usr/bin/python3
"""The hour-glass booking study of docs/model.md 2.7.2: how much of energy_hourglass the stiffness
form's springs hold at the end of a run, and the hour-glass ratios, for a towed wheel at 80 m/s on
soil A (12 m domain, 145 x 10 nodes, 0.06 s) on the source's grid and refined once, under both
kinematics. Each run takes a few seconds.

  /usr/bin/python3 scripts/hourglass_booking_study.py [--program build/release/wheelsoil]
  /usr/bin/python3 scripts/hourglass_booking_study.py --check    # the table in docs/model.md is this one
"""
import argparse
import csv
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "model.md"
BEGIN = "<!-- begin hourglass-booking: scripts/hourglass_booking_study.py -->"
END = "<!-- end hourglass-booking -->"
TOWED = ["wheel.motion=towed", "wheel.inertia=20", "wheel.angle=1", "wheel.speed=80", "wheel.omega=137",
         "domain.length=12", "domain.nodes_x=145", "solver.end_time=0.06"]
CASES = [("updated-lagrangian", 1), ("updated-lagrangian", 2), ("small-strain", 1), ("small-strain", 2)]


def run(program, sets, directory):
    command = [str(program), "run"]
    for s in sets + ["output.figures=false", "output.vtk=false"]:
        command += ["--set", s]
    command += ["-o", str(directory), "--overwrite", "--quiet"]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    last = list(csv.DictReader(open(directory / "history.csv")))[-1]
    return json.loads((directory / "summary.json").read_text()), last


def table(program):
    rows = ["| kinematics | refine | energy_hourglass (J/m) | held by the springs (J/m) | stored fraction | "
            "hour-glass energy ratio | hour-glass work ratio | mean hour-glass load share |",
            "|---|---|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for k, (kinematics, refine) in enumerate(CASES):
            s, last = run(program, TOWED + [f"solver.kinematics={kinematics}", f"domain.refine={refine}"],
                          pathlib.Path(tmp) / f"run{k}")
            r = s["results"]
            rows.append(f"| {kinematics} | {refine} | {float(last['energy_hourglass']):.0f} | "
                        f"{float(last['hourglass_spring_energy']):.0f} | {r['hourglass_stored_fraction']:.3f} | "
                        f"{r['hourglass_energy_ratio']:.3f} | {r['hourglass_work_ratio']:.4f} | "
                        f"{r['mean_hourglass_load_share']:.3f} |")
    return "\n".join(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--program", default=str(ROOT / "build" / "release" / "wheelsoil"))
    parser.add_argument("--check", action="store_true", help="compare with the table in docs/model.md")
    args = parser.parse_args()
    made = table(args.program)
    if not args.check:
        print(made)
        return 0
    text = DOC.read_text()
    documented = text.split(BEGIN, 1)[1].split(END, 1)[0].strip() if BEGIN in text and END in text else None
    if documented != made:
        print(f"{DOC} 2.7.2: the hour-glass booking table differs from what the script makes now:\n"
              f"documented:\n{documented}\nmade:\n{made}", file=sys.stderr)
        return 1
    print("docs/model.md 2.7.2: the hour-glass booking table is reproduced")
    return 0


if __name__ == "__main__":
    sys.exit(main())
