#!/usr/bin/env bash
# The plastic-soil study of docs/plastic-soil.md: the reference landing (thesis/landing-soil-{a,b,c}.toml)
# on the viscoelastic soils A, B, C and on their plastic versions (plastic-soil-{a,b,c}.toml); a
# towed 29 x 11.0-10 tire (plastic-speed-sweep.toml) at 5-80 m/s on plastic soils A, B, C and on
# viscoelastic soil A; the soil-bin wheel on LETE sand and on a clayey soil (plastic-lete-sand.toml,
# plastic-clayey-soil.toml) and on their elastic-only versions; the robustness trials of the towed
# tire at 30 m/s. The viscoelastic-only and elastic-only scenarios are written from the plastic ones
# (the yield keys dropped, the model renamed) into OUT_DIR/scenarios/. Writes OUT_DIR/<case>/ run
# directories, then OUT_DIR/study.csv, the Markdown tables and the figures
# (scripts/plot_plastic_study.py). A run that stops (inverted element, energy growth) is kept and
# reported as such: `wheelsoil run` exits 1 for it and the study goes on.
#   bash scripts/plastic_study.sh [OUT_DIR] [FIGURE_DIR]
#   WHEELSOIL=/path/to/wheelsoil bash scripts/plastic_study.sh     (another binary)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/plastic-study}
figures=${2:-$out/figures}
bin=${WHEELSOIL:-build/release/wheelsoil}
[[ -x $bin ]] || make build
mkdir -p "$out/scenarios"
start=$(date +%s)

run() {  # name, then wheelsoil run arguments
  local name=$1; shift
  "$bin" run "$@" -o "$out/$name" --overwrite --quiet --threads 1 --set output.figures=false \
    --set output.vtk=false 2>"$out/$name.log" || echo "case $name: $(tail -n 1 "$out/$name.log")" >&2
}
elastic_only() {  # plastic scenario -> the same soil without yield: sls-mohr-coulomb -> sls, mohr-coulomb -> elastic
  local src=scenarios/$1.toml dst=$out/scenarios/$1-elastic.toml
  sed -E -e '/^(cohesion|friction_angle|dilation_angle)[[:space:]]*=/d' \
      -e 's/^model = "sls-mohr-coulomb"/model = "sls"/' -e 's/^model = "mohr-coulomb"/model = "elastic"/' \
      "$src" >"$dst"
  echo "$dst"
}

# Soils B and C (Table 6.2 of the thesis) (soil keys of scenarios/thesis/landing-soil-{b,c}.toml).
soil_b=(--set 'soil.E2="2500 psi"' --set soil.poisson=0.186 --set 'soil.E2_over_eta1="0.7 1/s"'
        --set 'soil.density="1357 kg/m^3"')
soil_c=(--set 'soil.E2="4800 psi"' --set soil.poisson=0.187 --set 'soil.E2_over_eta1="0.8 1/s"'
        --set 'soil.density="1475 kg/m^3"')

# 1. Free landings of the reference tire (95 mph, 13.9 deg) on the viscoelastic and the plastic soils,
# both under the thesis's numerics of scenarios/thesis/ (the shipped plastic-soil-*.toml name the
# default numerics on an ALE mesh): the soils compared alone.
thesis_numerics=(--set solver.kinematics=small-strain --set solver.hourglass=last-harkness --set solver.mesh_motion=lagrangian)
for s in a b c; do
  run "landing-$s-sls" "scenarios/thesis/landing-soil-$s.toml"
  run "landing-$s-plastic" "scenarios/plastic-soil-$s.toml" "${thesis_numerics[@]}"
done

# 1b. The 707-class gear landing of scenarios/landing-gear-367-80.toml (docs/landing-gear.md) on
# soils A, B, C and on their plastic versions (s_u = CI / 15), solver.safety = 0.3 for all six
# (with the default 0.5 the gear on plastic soil A stops with an inverted element at 0.063 s).
gear=scenarios/landing-gear-367-80.toml
gear_plastic=$out/scenarios/landing-gear-367-80-plastic.toml
sed -E 's/^model = "sls"/model = "sls-mohr-coulomb"/' "$gear" >"$gear_plastic"
run gear-a-sls "$gear" --set solver.safety=0.3
run gear-a-plastic "$gear_plastic" --set solver.safety=0.3 --set 'soil.cohesion="36.77 kPa"' --set soil.friction_angle=0
run gear-b-sls "$gear" --set solver.safety=0.3 "${soil_b[@]}"
run gear-b-plastic "$gear_plastic" --set solver.safety=0.3 "${soil_b[@]}" --set 'soil.cohesion="55.16 kPa"' --set soil.friction_angle=0
run gear-c-sls "$gear" --set solver.safety=0.3 "${soil_c[@]}"
run gear-c-plastic "$gear_plastic" --set solver.safety=0.3 "${soil_c[@]}" --set 'soil.cohesion="73.54 kPa"' --set soil.friction_angle=0

# 2. Towed 29 x 11.0-10 tire, 5000 lbf, 3 m of travel. solver.safety = 0.3 (default 0.5): with it
# the runs at 30 and 40 m/s on plastic soil A complete (section "Robustness" of the document).
sweep=scenarios/plastic-speed-sweep.toml
sweep_sls=$(elastic_only plastic-speed-sweep)
for v in 5 10 15 20 30 40 50 60 80; do
  at=(--set wheel.speed=$v --set "wheel.omega=$(/usr/bin/python3 -c "print(f'{$v / 0.3683:.4f}')")"
      --set "solver.end_time=$(/usr/bin/python3 -c "print(3.0 / $v)")")
  run "towed-a-plastic-$v" "$sweep" "${at[@]}" --set solver.safety=0.3
  run "towed-a-sls-$v" "$sweep_sls" "${at[@]}" --set solver.safety=0.3
  run "towed-b-plastic-$v" "$sweep" "${at[@]}" --set solver.safety=0.3 "${soil_b[@]}" --set 'soil.cohesion="55.16 kPa"'
  run "towed-c-plastic-$v" "$sweep" "${at[@]}" --set solver.safety=0.3 "${soil_c[@]}" --set 'soil.cohesion="73.54 kPa"'
  run "default-a-plastic-$v" "$sweep" "${at[@]}"     # the default safety 0.5, for the record
done

# 3. Robustness trials: the towed tire on plastic soil A at 30 m/s, one setting changed at a time.
at30=(--set wheel.speed=30 --set wheel.omega=81.4553 --set solver.end_time=0.1)
run robust-default "$sweep" "${at30[@]}"
run robust-fb-viscous "$sweep" "${at30[@]}" --set solver.hourglass=flanagan-belytschko-viscous
run robust-hourglass-0.15 "$sweep" "${at30[@]}" --set solver.hourglass_strength=0.15
run robust-safety-0.3 "$sweep" "${at30[@]}" --set solver.safety=0.3
run robust-refine-2 "$sweep" "${at30[@]}" --set domain.refine=2
run robust-small-strain "$sweep" "${at30[@]}" --set solver.kinematics=small-strain

# 4. The soil-bin wheel at 1 m/s on LETE sand and on the clayey soil (Wong Table 2.3), and on the
# same soils without yield (linear elastic, the same E and nu).
for s in lete-sand clayey-soil; do
  run "bin-$s-plastic" "scenarios/plastic-$s.toml"
  run "bin-$s-elastic" "$(elastic_only "plastic-$s")"
done

echo "study runs: $(( $(date +%s) - start )) s wall time" >&2
/usr/bin/python3 scripts/plot_plastic_study.py "$out" "$figures"
