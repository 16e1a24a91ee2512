#!/usr/bin/env bash
# The reference landing study of docs/reference-landing.md (model.md 8): soils A, B, C; the moment of
# inertia and centripetal-term study; the wheel-radius study; a mesh-refinement study of soil A
# (domain.refine = 1, 2, 4, 8 of the thesis's 45 x 10 grid), with the thesis's hour-glass control and
# with the two Flanagan-Belytschko forms (model.md 2.7). Writes out/study/<case>/ run
# directories and out/study/study.csv, one row per case.
#   bash scripts/reference_study.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/study}
bin=build/release/wheelsoil
[[ -x $bin ]] || make build
mkdir -p "$out"

run() {  # name, then wheelsoil run arguments
  local name=$1; shift
  "$bin" run "$@" -o "$out/$name" --overwrite --quiet || echo "case $name: run failed (status $?)" >&2
}

for soil in a b c; do run "soil-$soil" "scenarios/thesis/landing-soil-$soil.toml"; done
# Moment of inertia (solid disc m r^2/2 = 0.774, hoop m r^2 = 1.548, a real tire and wheel ~20 kg m^2)
for inertia in 1.548 20; do run "soil-a-inertia-$inertia" scenarios/thesis/landing-soil-a.toml --set wheel.inertia=$inertia; done
run "soil-a-no-centripetal" scenarios/thesis/landing-soil-a.toml --set contact.centripetal=false
run "soil-a-inertia-20-no-centripetal" scenarios/thesis/landing-soil-a.toml --set wheel.inertia=20 --set contact.centripetal=false
# The tire held at the aircraft's speed (towed: v_x prescribed), light and realistic inertia
for inertia in 0.774 20; do run "soil-a-towed-inertia-$inertia" scenarios/thesis/landing-soil-a.toml --set wheel.motion=towed --set wheel.inertia=$inertia; done
# Wheel radius (mass, load fixed; inertia m r^2/2 follows the radius)
for r in 20 26 30; do run "soil-a-radius-$r-in" scenarios/thesis/landing-soil-a.toml --set "wheel.radius=\"$r in\""; done
# Mesh refinement: domain.refine = 1, 2, 4, 8 splits every element of the thesis's 45 x 10 grid
# into k x k; the grid lines, the grading and the touch-down point stay (model.md 6.1). refine = 1
# is the case soil-a; soil-a-mesh-LEVEL is refine = 2^LEVEL (the names scripts/plot_study.py reads).
for level in 1 2 3; do
  run "soil-a-mesh-$level" scenarios/thesis/landing-soil-a.toml --set domain.refine=$((1 << level)) \
      --set output.figures=false
done
# Hour-glass control: the same mesh study with the Flanagan-Belytschko stiffness (the default of a
# scenario that names none) and viscous forms; soil-a-hg-FORM-mesh-LEVEL is refine = 2^LEVEL.
for form in flanagan-belytschko flanagan-belytschko-viscous; do
  for level in 0 1 2 3; do
    run "soil-a-hg-$form-mesh-$level" scenarios/thesis/landing-soil-a.toml --set solver.hourglass=$form \
        --set domain.refine=$((1 << level)) --set output.figures=false
  done
done

/usr/bin/python3 - "$out" <<'PY'
import csv, json, pathlib, sys
out = pathlib.Path(sys.argv[1])
rows = []
for d in sorted(p for p in out.iterdir() if (p / "summary.json").exists()):
    s = json.loads((d / "summary.json").read_text())
    r, w, dv = s["results"], s["inputs"]["wheel"], s["derived"]
    rows.append({"case": d.name, "status": s["run"]["status"], "elements": dv["elements"],
                 "radius": w["radius"], "inertia": w["inertia"],
                 "centripetal": s["inputs"]["contact"]["centripetal"],
                 "peak_drag_ratio": r.get("peak_drag_ratio"), "t_peak_drag": r.get("t_peak_drag"),
                 "peak_sinkage_ratio": r.get("peak_sinkage_ratio"), "t_peak_sinkage": r.get("t_peak_sinkage"),
                 "max_contact_nodes": r.get("max_contact_nodes"), "end_time": r["end_time"],
                 "final_vx": r["final"]["vx_w"], "final_omega": r["final"]["omega"],
                 "hourglass": s["inputs"]["solver"]["hourglass"],
                 "hourglass_energy_ratio": r.get("hourglass_energy_ratio"),
                 "energy_balance_error": r["energy_balance_error"], "steps": r["steps"],
                 "wall_seconds": s["run"]["wall_seconds"]})
with open(out / "study.csv", "w", newline="") as f:
    wr = csv.DictWriter(f, fieldnames=list(rows[0]))
    wr.writeheader()
    wr.writerows(rows)
print(f"{out / 'study.csv'}: {len(rows)} cases")
PY
/usr/bin/python3 scripts/plot_study.py "$out" "$out/figures"
