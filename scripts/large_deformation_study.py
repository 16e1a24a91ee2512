#!/usr/bin/python3
"""The tables of docs/large-deformation.md: the ALE soil (solver.mesh_motion = "ale", model.md 2.10)
against the Lagrangian mesh on the cases a Lagrangian mesh cannot carry.

  /usr/bin/python3 scripts/large_deformation_study.py            # print the tables
  /usr/bin/python3 scripts/large_deformation_study.py --check    # compare with the page

1. The towed 29 x 11.0-10 tire (scenarios/plastic-speed-sweep.toml) over 3 m at 5-80 m/s on plastic
   soils A, B, C (s_u = CI / 15), Lagrangian and ALE with the defaults of [solver.ale].
2. The gear landing (scenarios/landing-gear-367-80.toml) on viscoelastic soil A and on plastic
   soils A, B, C, Lagrangian and ALE.
3. Refinement (domain.refine = 1, 2, 4): the towed tire at 30 m/s on plastic soil A with ALE, and
   the gear on viscoelastic soil A with both meshes; the observed order p = ln((f1 - f2) / (f2 -
   f4)) / ln 2 and the grid-convergence index of the finest pair, GCI = 1.25 |f2 - f4| / (2^p - 1)
   (Roache 1994), where the three values are monotone.
Every run uses one thread; a run that stops (an inverted element) is kept and reported so.
"""
import concurrent.futures
import json
import math
import pathlib
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import doc_table  # noqa: E402

ROOT = doc_table.ROOT
TOWED = ROOT / "scenarios" / "plastic-speed-sweep.toml"
GEAR = ROOT / "scenarios" / "landing-gear-367-80.toml"
SPEEDS = (5, 10, 15, 20, 30, 45, 60, 80)
RADIUS = 0.3683  # m, 14.5 in
# Soils B and C (Table 6.2 of the thesis) with s_u = CI / 15 (docs/plastic-soil.md).
SOILS = {
    "A": ['soil.cohesion="36.77 kPa"'],
    "B": ['soil.E2="2500 psi"', "soil.poisson=0.186", 'soil.E2_over_eta1="0.7 1/s"', 'soil.density="1357 kg/m^3"',
          'soil.cohesion="55.16 kPa"'],
    "C": ['soil.E2="4800 psi"', "soil.poisson=0.187", 'soil.E2_over_eta1="0.8 1/s"', 'soil.density="1475 kg/m^3"',
          'soil.cohesion="73.54 kPa"'],
}
PLASTIC = ['soil.model="sls-mohr-coulomb"', "soil.friction_angle=0"]


def run(program, scenario, sets, directory):
    """One case into `directory` (a run that stops exits 1 and is kept); its summary."""
    command = [str(program), "run", str(scenario), "--threads", "1", "--quiet", "--overwrite", "-o", str(directory)]
    for s in sets + ["output.figures=false", "output.vtk=false"]:
        command += ["--set", s]
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return json.loads((pathlib.Path(directory) / "summary.json").read_text())


def status(summary):
    s = summary["run"]["status"]
    return "completed" if s == "completed" else ("stopped: inverted element" if "inverted" in s else s)


def mm(v):
    return "-" if v is None else f"{1000.0 * v:.1f}"


def towed(speed):
    return [f"wheel.speed={speed}", f"wheel.omega={speed / RADIUS:.4f}", f"solver.end_time={3.0 / speed}"]


def remap_share(r, history_last):
    """energy_remap over the work supplied (the external work and the initial kinetic energy)."""
    supplied = history_last["work_external"] + r["initial_kinetic_energy"]
    return history_last["energy_remap"] / supplied if supplied else float("nan")


def last_row(directory):
    lines = (pathlib.Path(directory) / "history.csv").read_text().splitlines()
    return dict(zip(lines[0].split(","), (float(v) for v in lines[-1].split(","))))


def make_tables(program):
    cases = {}
    for soil in SOILS:
        for v in SPEEDS:
            for mesh in ("lagrangian", "ale"):
                cases[f"towed-{soil}-{v}-{mesh}"] = (TOWED, SOILS[soil] + towed(v) + [f'solver.mesh_motion="{mesh}"'])
    for soil in ("sls-A",) + tuple(SOILS):
        for mesh in ("lagrangian", "ale"):
            sets = [] if soil == "sls-A" else PLASTIC + SOILS[soil]
            cases[f"gear-{soil}-{mesh}"] = (GEAR, sets + [f'solver.mesh_motion="{mesh}"'])
    for refine in (1, 2, 4):
        cases[f"refine-towed-{refine}"] = (TOWED, SOILS["A"] + towed(30) + ['solver.mesh_motion="ale"', f"domain.refine={refine}"])
        for mesh in ("lagrangian", "ale"):
            cases[f"refine-gear-{mesh}-{refine}"] = (GEAR, [f'solver.mesh_motion="{mesh}"', f"domain.refine={refine}"])
    with tempfile.TemporaryDirectory() as tmp:
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            futures = {name: pool.submit(run, program, sc, sets, pathlib.Path(tmp) / name) for name, (sc, sets) in cases.items()}
            summaries = {name: f.result() for name, f in futures.items()}
        rows = {name: last_row(pathlib.Path(tmp) / name) for name in cases}
    out = []
    for soil in SOILS:
        t = [f"| plastic soil {soil}, towed | Lagrangian | ALE: status | end time (s) | corners (deg) | rut depth (mm) "
             "| peak sinkage (mm) | mean drag ratio | energy_remap / supplied | hour-glass ratio |",
             "|---|---|---|---|---|---|---|---|---|---|"]
        for v in SPEEDS:
            lag, ale = summaries[f"towed-{soil}-{v}-lagrangian"], summaries[f"towed-{soil}-{v}-ale"]
            lr, ar = lag["results"], ale["results"]
            lag_cell = "completed" if status(lag) == "completed" else f"stopped at {lr['end_time']:.3f} s"
            t.append(f"| {v} m/s | {lag_cell} | {status(ale)} | {ar['end_time']:.3f} | "
                     f"{ar['min_corner_angle']:.0f}-{ar['max_corner_angle']:.0f} | "
                     f"{mm(ar.get('rut_depth'))} | {mm(ar['peak_sinkage'])} | {ar['mean_drag_ratio']:.3f} | "
                     f"{remap_share(ar, rows[f'towed-{soil}-{v}-ale']):.3f} | {ar['hourglass_energy_ratio']:.2f} |")
        out.append("\n".join(t))
    t = ["| gear landing | mesh | status | end time (s) | smallest corner (deg) | peak sinkage (mm) | rut depth (mm) "
         "| mean drag ratio | hour-glass load share, peak (5 ms) | mean |", "|---|---|---|---|---|---|---|---|---|---|"]
    for soil in ("sls-A",) + tuple(SOILS):
        for mesh in ("lagrangian", "ale"):
            s = summaries[f"gear-{soil}-{mesh}"]
            r = s["results"]
            name = "viscoelastic soil A" if soil == "sls-A" else f"plastic soil {soil}"
            t.append(f"| {name} | {mesh} | {status(s)} | {r['end_time']:.3f} | {r['min_corner_angle']:.1f} | "
                     f"{mm(r['peak_sinkage'])} | {mm(r.get('rut_depth'))} | {r['mean_drag_ratio']:.3f} | "
                     f"{r['peak_hourglass_load_share_filtered']:.3f} | {r['mean_hourglass_load_share']:.3f} |")
    out.append("\n".join(t))

    def convergence(label, names, key, scale=1.0, fmt="{:.2f}"):
        f = [summaries[n]["results"].get(key) for n in names]
        if any(v is None for v in f):
            return f"| {label} | " + " | ".join("-" if v is None else fmt.format(scale * v) for v in f) + " | - | - |"
        f1, f2, f4 = (scale * v for v in f)
        monotone = (f1 - f2) * (f2 - f4) > 0
        if monotone and abs(f2 - f4) > 0:
            p = math.log(abs((f1 - f2) / (f2 - f4))) / math.log(2.0)
            gci = 1.25 * abs(f2 - f4) / (2.0 ** p - 1.0) if p > 0 else float("nan")
            tail = f"{p:.2f} | {fmt.format(gci)} ({100 * gci / abs(f4):.1f} %) |"
        else:
            tail = "not monotone | - |"
        return f"| {label} | {fmt.format(f1)} | {fmt.format(f2)} | {fmt.format(f4)} | {tail}"

    t = ["| quantity | refine 1 | refine 2 | refine 4 | observed order | GCI of refine 4 |", "|---|---|---|---|---|---|"]
    towed_names = [f"refine-towed-{k}" for k in (1, 2, 4)]
    t.append(convergence("towed, plastic A, 30 m/s, ALE: rut depth (mm)", towed_names, "rut_depth", 1000.0, "{:.1f}"))
    t.append(convergence("towed, plastic A, 30 m/s, ALE: peak sinkage (mm)", towed_names, "peak_sinkage", 1000.0, "{:.1f}"))
    t.append(convergence("towed, plastic A, 30 m/s, ALE: mean drag ratio", towed_names, "mean_drag_ratio", 1.0, "{:.3f}"))
    for mesh in ("lagrangian", "ale"):
        names = [f"refine-gear-{mesh}-{k}" for k in (1, 2, 4)]
        t.append(convergence(f"gear, viscoelastic A, {mesh}: peak sinkage (mm)", names, "peak_sinkage", 1000.0, "{:.1f}"))
        t.append(convergence(f"gear, viscoelastic A, {mesh}: rut depth (mm)", names, "rut_depth", 1000.0, "{:.1f}"))
        t.append(convergence(f"gear, viscoelastic A, {mesh}: mean drag ratio", names, "mean_drag_ratio", 1.0, "{:.3f}"))
    for k in (1, 2, 4):
        s = summaries[f"refine-towed-{k}"]
        t.append(f"| towed at refine {k}: status, smallest corner (deg), remaps | {status(s)} | "
                 f"{s['results']['min_corner_angle']:.1f} | {s['derived'].get('ale_remaps')} | | |")
    out.append("\n".join(t))
    t = ["| gear, viscoelastic soil A | refine 1 | refine 2 | refine 4 |", "|---|---|---|---|"]
    for key, label, scale, fmt in (("peak_sinkage", "peak sinkage, ALE - Lagrangian (mm)", 1000.0, "{:+.2f}"),
                                   ("mean_drag_ratio", "mean drag ratio, ALE - Lagrangian", 1.0, "{:+.4f}")):
        cells = []
        for k in (1, 2, 4):
            a, b = (summaries[f"refine-gear-{m}-{k}"]["results"][key] for m in ("ale", "lagrangian"))
            cells.append(fmt.format(scale * (a - b)) + f" ({100 * (a - b) / b:+.2f} %)")
        t.append(f"| {label} | " + " | ".join(cells) + " |")
    out.append("\n".join(t))
    return "\n\n".join(out)


if __name__ == "__main__":
    sys.exit(doc_table.main(__doc__, make_tables, "docs/large-deformation.md", "<!-- large-deformation-study begin -->",
                            "<!-- large-deformation-study end -->", "study tables"))
