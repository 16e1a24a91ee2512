#!/usr/bin/env bash
# Whole-run speed (docs/performance.md): run.element_updates_per_second of
#   - the landing on soil A on a uniform 360 x 80 grid to 0.01 s, with the defaults of a scenario
#     (updated Lagrangian, Flanagan-Belytschko), all outputs, then without field snapshots;
#   - the reference landing at domain.refine = 8 (352 x 72 elements, to 0.06 s), as the scenario
#     has it (the thesis's scheme) and with the defaults;
# each on 1 and 2 threads, REPEAT times (default 3). Compare with `make bench`
# (BM_SoilStep/360/80/*) run alongside. Usage: scripts/whole_run_speed.sh [BINARY] [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/release/wheelsoil}
REPEAT=${2:-3}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
DEFAULTS=(--set solver.hourglass=flanagan-belytschko --set solver.kinematics=updated-lagrangian)
GRID360=(--set domain.packing_y=0 --set domain.nodes_x=361 --set domain.nodes_y=81 --set solver.end_time=0.01)
rate() {  # label, then the run's arguments
  local label=$1; shift
  for threads in 1 2; do
    local rates=()
    for _ in $(seq "$REPEAT"); do
      "$BIN" run scenarios/landing-soil-a.toml -o "$OUT/run" --overwrite -q --threads "$threads" \
        --set output.figures=false "$@" 2>/dev/null || true
      rates+=("$(/usr/bin/python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["run"]; print("%.1f" % (r["element_updates_per_second"] / 1e6))' "$OUT/run/summary.json")")
    done
    echo "$label, $threads thread(s): ${rates[*]} M element updates/s"
  done
}
rate "360x80 to 0.01 s, defaults, all outputs" "${GRID360[@]}" "${DEFAULTS[@]}"
rate "360x80 to 0.01 s, defaults, no snapshots" "${GRID360[@]}" "${DEFAULTS[@]}" --set output.vtk=false
rate "refine 8, the thesis's scheme, all outputs" --set domain.refine=8
rate "refine 8, defaults, all outputs" --set domain.refine=8 "${DEFAULTS[@]}"
