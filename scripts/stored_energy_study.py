#!/usr/bin/python3
"""The stored-energy study of docs/model.md 3.6: the soil's recoverable elastic energy measured from
its state (`stored_elastic_energy`) against the stress work the run booked (`strain_energy`, the
stress work less the plastic dissipation) at the end of a run. A 50 kPa strip load, 0.4 m wide, on
a damped 4 m x 2 m block (fixed bottom, roller sides) brought to rest, for each model and both
kinematics; the reference landing and plastic soil A's landing at two time steps; the towed wheel
of the hour-glass booking study at 20, 40 and 80 m/s, and on a closed elastic box at two time
steps. About 15 s.

  /usr/bin/python3 scripts/stored_energy_study.py [--program build/release/wheelsoil]
  /usr/bin/python3 scripts/stored_energy_study.py --check    # the table in docs/model.md is this one
"""
import csv
import pathlib
import sys
import tempfile

from doc_table import ROOT, main, run_wheelsoil

BEGIN = "<!-- begin stored-energy: scripts/stored_energy_study.py -->"
END = "<!-- end stored-energy -->"
STRIP = ["wheel.enabled=false", "domain.length=4", "domain.depth=2", "domain.nodes_x=41", "domain.nodes_y=21",
         "domain.packing_y=0", "soil.density=1218", "soil.damping=200", "boundaries.bottom=fixed",
         "boundaries.rear=roller", "boundaries.front=roller", 'boundaries.firm_base_depth="none"',
         "boundaries.surface_load.pressure=50e3", "boundaries.surface_load.x_min=1.8",
         "boundaries.surface_load.x_max=2.2", "solver.end_time=0.3"]
ELASTIC = ["soil.E=11.03e6", "soil.poisson=0.3"]
UL_FB = ["solver.kinematics=updated-lagrangian", "solver.hourglass=flanagan-belytschko"]
# The shipped plastic landing moves its mesh apart from the soil (ALE); this study is of the Lagrangian step.
LAGRANGIAN = ["solver.mesh_motion=lagrangian"]
# A closed elastic box without gravity: what the soil stores stays in it.
CLOSED = ["soil.model=elastic", "boundaries.bottom=fixed", "boundaries.rear=roller", "boundaries.front=roller",
          "soil.initial_stress=none", "solver.gravity=0", "solver.residual_force=false", "contact.friction=0"]
# The towed wheel of scripts/hourglass_booking_study.py (the defaults: updated Lagrangian, stiffness form).
TOWED = ["wheel.motion=towed", "wheel.inertia=20", "wheel.angle=1", "wheel.speed=80", "wheel.omega=137",
         "domain.length=12", "domain.nodes_x=145", "solver.end_time=0.06"]
CASES = [
    ("strip, elastic", None, STRIP + ELASTIC + ["soil.model=elastic"]),
    ("strip, elastic, small strain", None, STRIP + ELASTIC + ["soil.model=elastic", "solver.kinematics=small-strain"]),
    ("strip, mohr-coulomb (c = 12 kPa)", None,
     STRIP + ELASTIC + ["soil.model=mohr-coulomb", "soil.cohesion=12e3", "soil.friction_angle=0"]),
    ("strip, drucker-prager (c = 8 kPa, 10 deg)", None,
     STRIP + ELASTIC + ["soil.model=drucker-prager", "soil.cohesion=8e3", "soil.friction_angle=10"]),
    ("strip, sls (E2/eta1 = 100 1/s)", None, STRIP + ["soil.E2_over_eta1=100"]),
    ("reference landing, safety 0.5", "scenarios/thesis/landing-soil-a.toml", UL_FB),
    ("reference landing, safety 0.125", "scenarios/thesis/landing-soil-a.toml", UL_FB + ["solver.safety=0.125"]),
    ("plastic soil A landing, safety 0.5", "scenarios/plastic-soil-a.toml", UL_FB + LAGRANGIAN),
    ("plastic soil A landing, safety 0.125", "scenarios/plastic-soil-a.toml", UL_FB + LAGRANGIAN + ["solver.safety=0.125"]),
    ("towed wheel, soil A, 20 m/s", None, TOWED + ["wheel.speed=20", "wheel.omega=34", "solver.end_time=0.24"]),
    ("towed wheel, soil A, 80 m/s", None, TOWED),
    ("towed wheel, soil A, 80 m/s, small strain", None, TOWED + ["solver.kinematics=small-strain"]),
    ("towed wheel, elastic soil, 40 m/s, small strain", None,
     TOWED + ["soil.model=elastic", "solver.kinematics=small-strain", "wheel.speed=40", "wheel.omega=68.5",
              "solver.end_time=0.12"]),
] + [(f"towed wheel, elastic soil, closed box, {speed} m/s, safety {safety}", None,
      TOWED + CLOSED + [f"wheel.speed={speed}", f"wheel.omega={speed / 0.5842:.1f}", f"solver.safety={safety}"])
     for speed in (40, 80) for safety in (0.5, 0.125)]


def table(program):
    rows = ["| case | strain_energy, booked (J/m) | energy_plastic (J/m) | stored_elastic_energy (J/m) | stored / booked |",
            "|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for k, (name, scenario, sets) in enumerate(CASES):
            directory = pathlib.Path(tmp) / f"run{k}"
            run_wheelsoil(program, ROOT / scenario if scenario else None, sets, directory)
            last = list(csv.DictReader(open(directory / "history.csv")))[-1]
            booked, stored = float(last["strain_energy"]), float(last["stored_elastic_energy"])
            plastic = f"{float(last['energy_plastic']):.1f}" if "energy_plastic" in last else "-"
            rows.append(f"| {name} | {booked:.1f} | {plastic} | {stored:.1f} | {stored / booked:.4f} |")
    return "\n".join(rows)


if __name__ == "__main__":
    sys.exit(main(__doc__.splitlines()[0], table, "docs/model.md", BEGIN, END, "3.6"))
