#!/usr/bin/env bash
# The landing-gear study of docs/landing-gear.md (model.md 5.5): scenarios/landing-gear-367-80.toml
# on soils A, B, C; lift factor, sink rate and tire inertia on soil A; a speed sweep 10-80 m/s on
# soil A with the gear and with the towed wheel; the tire radius (inertia, mass and share fixed). Writes out/gear-study/<case>/ run directories,
# then out/gear-study/study.csv, the Markdown tables and the figures (scripts/plot_gear_study.py).
#   bash scripts/gear_study.sh [OUT_DIR] [FIGURE_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/gear-study}
figures=${2:-$out/figures}
bin=build/release/wheelsoil
[[ -x $bin ]] || make build
mkdir -p "$out"
scenario=scenarios/landing-gear-367-80.toml

run() {  # name, then wheelsoil run arguments; the run's warnings are printed with its case's name
  local name=$1 status=0; shift
  "$bin" run "$@" -o "$out/$name" --overwrite --quiet --set output.figures=false --set output.vtk=false \
    2>"$out/$name.log" || status=$?
  sed "s/^/case $name: /" "$out/$name.log" >&2
  if ((status != 0)); then echo "case $name: run failed (status $status)" >&2; fi
}
angle() {  # path angle (deg) of a sink rate $1 (m/s) at a speed $2 (m/s)
  /usr/bin/python3 -c "import math; print(f'{math.degrees(math.asin($1 / $2)):.6f}')"
}
# Soils B and C of scenarios/thesis/landing-soil-{b,c}.toml (Table 6.2 of the thesis)
soil_b=(--set 'soil.E2="2500 psi"' --set soil.poisson=0.186 --set 'soil.E2_over_eta1="0.7 1/s"'
        --set 'soil.density="1357 kg/m^3"')
soil_c=(--set 'soil.E2="4800 psi"' --set soil.poisson=0.187 --set 'soil.E2_over_eta1="0.8 1/s"'
        --set 'soil.density="1475 kg/m^3"')
run soil-a "$scenario"
run soil-b "$scenario" "${soil_b[@]}"
run soil-c "$scenario" "${soil_c[@]}"
for k in 0.7 0.85; do run "lift-$k" "$scenario" --set gear.lift_factor=$k; done
for v in 1 2; do run "sink-$v" "$scenario" --set wheel.angle="$(angle $v 42.4)"; done
for i in 10 60; do run "inertia-$i" "$scenario" --set wheel.inertia=$i; done
for r in 20 26 30; do run "radius-$r" "$scenario" --set "wheel.radius=\"$r in\""; done
# Speed sweep at the 10 ft/s sink rate: the run covers about 4 m of runway (at least 0.05 s).
for v in 10 20 30 35 40 45 50 60 80; do
  t=$(/usr/bin/python3 -c "print(max(0.05, 4.0 / $v))")
  a=$(angle 3.048 $v)
  run "speed-$v" "$scenario" --set wheel.speed=$v --set wheel.angle="$a" --set solver.end_time="$t" \
      --set 'domain.length="40 ft"' --set domain.nodes_x=147
  run "towed-speed-$v" --set wheel.motion=towed --set wheel.mass=80 --set wheel.inertia=20 \
      --set 'wheel.load=[0, "9300 lbf"]' --set wheel.speed=$v --set wheel.angle="$a" --set solver.end_time="$t" \
      --set 'domain.length="40 ft"' --set domain.nodes_x=147
done
/usr/bin/python3 scripts/plot_gear_study.py "$out" "$figures"
