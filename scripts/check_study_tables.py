#!/usr/bin/python3
"""Checks that the tables of a study's page in docs/ are the ones its script makes now.

  /usr/bin/python3 scripts/check_study_tables.py gear       # docs/landing-gear.md, scripts/gear_study.sh
  /usr/bin/python3 scripts/check_study_tables.py plastic    # docs/plastic-soil.md, scripts/plastic_study.sh
  /usr/bin/python3 scripts/check_study_tables.py compacting # docs/compacting-soil.md, scripts/compacting_soil_study.py
  /usr/bin/python3 scripts/check_study_tables.py tandem     # docs/tandem.md, scripts/tandem_study.py
  /usr/bin/python3 scripts/check_study_tables.py ground-roll  # docs/ground-roll.md, scripts/ground_roll_study.py

Runs the study into a temporary directory (its figures too, so that docs/figures is left as it is),
splits what it prints into Markdown tables and requires each to appear in the page verbatim.
Exit status 0 when they all do, 1 otherwise (naming the first table that differs and its
closest counterpart in the page).
"""
import difflib
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
STUDIES = {
    "gear": ("scripts/gear_study.sh", "docs/landing-gear.md"),
    "plastic": ("scripts/plastic_study.sh", "docs/plastic-soil.md"),
    "compacting": ("scripts/compacting_soil_study.py", "docs/compacting-soil.md"),
    "tandem": ("scripts/tandem_study.py", "docs/tandem.md"),
    "ground-roll": ("scripts/ground_roll_study.py", "docs/ground-roll.md"),
}


def tables(text):
    return [block.strip() for block in text.strip().split("\n\n") if block.strip().startswith("|")]


def main():
    if len(sys.argv) != 2 or sys.argv[1] not in STUDIES:
        print(__doc__, file=sys.stderr)
        return 2
    script, page = STUDIES[sys.argv[1]]
    with tempfile.TemporaryDirectory() as tmp:
        if script.endswith(".py"):  # a Python study takes the program, then its directories
            command = ["/usr/bin/python3", str(ROOT / script), str(ROOT / "build/release/wheelsoil"),
                       os.path.join(tmp, "study"), os.path.join(tmp, "figures")]
        else:
            command = ["bash", str(ROOT / script), tmp, os.path.join(tmp, "figures")]
        made = subprocess.run(command, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    doc = (ROOT / page).read_text()
    doc_tables = tables(doc.replace("\n\n", "\n\n"))
    missing = [t for t in tables(made) if t not in doc]
    if not missing:
        print(f"{page}: the {len(tables(made))} tables of {script} are reproduced")
        return 0
    first = missing[0]
    closest = max(doc_tables, key=lambda d: difflib.SequenceMatcher(None, d, first).ratio(), default="")
    diff = "\n".join(difflib.unified_diff(closest.splitlines(), first.splitlines(), "in the page", "made now", lineterm=""))
    print(f"{page}: {len(missing)} table(s) of {script} differ from the page; the first:\n{diff}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
