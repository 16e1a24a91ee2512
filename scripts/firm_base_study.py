#!/usr/bin/python3
"""The firm base's study of docs/model.md 4.5: what the bottom of the soil does under a load that stays.

Runs the towed wheel of the issue that found the drift (soil A, 10 m/s, 0.6 s, a 12 m domain) and the
reference landing (scenarios/landing-soil-a.toml, 0.06 s) with the source's pure dashpot
(firm_base_depth = "none"), the default firm base (3 m) and a fixed bottom, and prints the table that
model.md 4.5 shows: the bottom's settlement under the wheel's path, the rut, the final sinkage and the
warning. Each run takes well under a second.

  /usr/bin/python3 scripts/firm_base_study.py [--program build/release/wheelsoil]
  /usr/bin/python3 scripts/firm_base_study.py --check    # the table in docs/model.md is this one
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "model.md"
BEGIN = "<!-- begin firm-base-study: scripts/firm_base_study.py -->"
END = "<!-- end firm-base-study -->"

TOWED = ["wheel.motion=towed", "wheel.inertia=20", "wheel.angle=1", "wheel.speed=10", "wheel.omega=17.1",
         "domain.length=12", "domain.nodes_x=145", "solver.end_time=0.6"]
CASES = [
    ("towed, 10 m/s, 0.6 s", None, TOWED),
    ("reference landing, 0.06 s", ROOT / "scenarios" / "landing-soil-a.toml", []),
]
BOTTOMS = [
    ('pure dashpot (`"none"`)', ['boundaries.firm_base_depth="none"']),
    ("firm base 3 m down (default)", ["boundaries.firm_base_depth=3"]),
    ("fixed at 1.22 m", ["boundaries.bottom=fixed"]),
]


def run(program, scenario, sets, directory):
    command = [str(program), "run"] + ([str(scenario)] if scenario else [])
    for s in sets + ["output.figures=false", "output.vtk=false"]:
        command += ["--set", s]
    command += ["-o", str(directory), "--overwrite", "--quiet"]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return json.loads((directory / "summary.json").read_text())


def mm(value):
    return "-" if value is None else f"{1e3 * value:.1f}"


def table(program):
    rows = ["| case | bottom | bottom settlement, mm | rut, mm | final sinkage, mm | bottom still sinking |",
            "|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for k, (case, scenario, sets) in enumerate(CASES):
            for b, (bottom, bottom_sets) in enumerate(BOTTOMS):
                s = run(program, scenario, sets + bottom_sets, pathlib.Path(tmp) / f"run{k}{b}")
                r = s["results"]
                radius = s["inputs"]["wheel"]["radius"]
                drifting = any("bottom is still sinking" in w for w in s["run"]["warnings"])
                rows.append(f"| {case} | {bottom} | {mm(r['bottom_settlement'])} | {mm(r['rut_depth'])} | "
                            f"{mm(r['final']['sinkage_ratio'] * radius)} | {'warned' if drifting else 'no'} |")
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
    if BEGIN not in text or END not in text:
        print(f"{DOC}: the markers {BEGIN!r} and {END!r} are missing", file=sys.stderr)
        return 1
    documented = text.split(BEGIN, 1)[1].split(END, 1)[0].strip()
    if documented != made:
        print(f"{DOC} 4.5: the firm base's table differs from what scripts/firm_base_study.py makes now:\n"
              f"documented:\n{documented}\nmade:\n{made}", file=sys.stderr)
        return 1
    print("docs/model.md 4.5: the firm base's table is reproduced")
    return 0


if __name__ == "__main__":
    sys.exit(main())
