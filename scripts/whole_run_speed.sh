#!/usr/bin/env bash
# Whole-run speed (docs/performance.md): run.element_updates_per_second of
#   - the landing on soil A on a uniform 360 x 80 grid to 0.01 s, with the defaults of a scenario
#     (updated Lagrangian, Flanagan-Belytschko), all outputs, then without field snapshots;
#   - the reference landing at domain.refine = 8 (352 x 72 elements, to 0.06 s), as the scenario
#     has it (the thesis's scheme) and with the defaults;
# and, in the same rounds, BM_SoilStep/360/80 (spinning and passive waiting), so that every
# figure is compared with a bench taken in the same minute on this noisy host. Each on 1 and 2
# threads, REPEAT rounds (default 3); prints the median and range of each.
# Usage: scripts/whole_run_speed.sh [BINARY] [REPEAT] [BENCH_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/release/wheelsoil}
REPEAT=${2:-3}
BENCH=${3:-build/release/wheelsoil_bench}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
DEFAULTS=(--set solver.hourglass=flanagan-belytschko --set solver.kinematics=updated-lagrangian)
GRID360=(--set domain.packing_y=0 --set domain.nodes_x=361 --set domain.nodes_y=81 --set solver.end_time=0.01)
rate() {  # label, threads, then the run's arguments: prints "label|threads|M/s"
  local label=$1 threads=$2; shift 2
  "$BIN" run scenarios/thesis/landing-soil-a.toml -o "$OUT/run" --overwrite -q --threads "$threads" \
    --set output.figures=false "$@" 2>/dev/null || true
  /usr/bin/python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["run"]; print("%s|%s|%.2f" % (sys.argv[2], sys.argv[3], r["element_updates_per_second"] / 1e6))' \
    "$OUT/run/summary.json" "$label" "$threads"
}
bench() {  # label, threads, wait policy
  local us
  us=$(OMP_WAIT_POLICY=$3 "$BENCH" --benchmark_filter="BM_SoilStep/360/80/$2/" --benchmark_min_time=0.3 2>/dev/null | awk '/^BM_/{print $2}')
  /usr/bin/python3 -c 'import sys; print("%s|%s|%.2f" % (sys.argv[1], sys.argv[2], 28800 / float(sys.argv[3])))' "$1" "$2" "$us"
}
for _ in $(seq "$REPEAT"); do
  for threads in 1 2; do
    rate "360x80 to 0.01 s, defaults, all outputs" "$threads" "${GRID360[@]}" "${DEFAULTS[@]}"
    rate "360x80 to 0.01 s, defaults, no snapshots" "$threads" "${GRID360[@]}" "${DEFAULTS[@]}" --set output.vtk=false
    bench "BM_SoilStep/360/80 (spinning)" "$threads" ACTIVE
    bench "BM_SoilStep/360/80 (passive waiting)" "$threads" PASSIVE
    rate "refine 8, the thesis's scheme, all outputs" "$threads" --set domain.refine=8
    rate "refine 8, defaults, all outputs" "$threads" --set domain.refine=8 "${DEFAULTS[@]}"
  done
done | /usr/bin/python3 -c '
import statistics, sys
rows = {}
for line in sys.stdin:
    label, threads, value = line.strip().split("|")
    rows.setdefault((label, threads), []).append(float(value))
for (label, threads), v in rows.items():
    print("%s, %s thread(s): median %.1f M/s (%.1f-%.1f, %d runs)" % (label, threads, statistics.median(v), min(v), max(v), len(v)))
'
