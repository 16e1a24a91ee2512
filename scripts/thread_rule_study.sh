#!/usr/bin/env bash
# The measurement behind the default thread count (docs/performance.md, "Threads by size"):
# wall time of whole runs of the gear landing (scenarios/landing-gear-367-80.toml, the demo) and of
# the plastic landing (scenarios/plastic-soil-a.toml, ALE) and the thesis's landing
# (scenarios/thesis/landing-soil-a.toml) at domain.refine = 1, 2, 4, 8, to their end time,
# all outputs but figures, on 1 thread and on all cores, REPEAT rounds (default 3), interleaved so
# that a noisy host slows both alike. Prints one Markdown row per case: elements, the median wall
# time on 1 and on N threads, and the ratio.
# A run that stops before its end (an inverted element) is shown as nan.
# Usage: scripts/thread_rule_study.sh [BINARY] [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/release/wheelsoil}
REPEAT=${2:-3}
ALL=$(nproc)
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
wall() {  # scenario, refine, threads: prints "elements seconds"
  rm -rf "$OUT/run"
  "$BIN" run "$1" -o "$OUT/run" --overwrite -q --threads "$3" --set output.figures=false \
    --set domain.refine="$2" 2>/dev/null || true
  /usr/bin/python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print(s["derived"]["elements"], s["run"]["wall_seconds"] if s["run"]["status"] == "completed" else "nan")' \
    "$OUT/run/summary.json"
}
echo "| scenario | refine | elements | 1 thread (s) | $ALL threads (s) | $ALL threads / 1 |"
echo "|---|---|---|---|---|---|"
for scenario in scenarios/landing-gear-367-80.toml scenarios/plastic-soil-a.toml scenarios/thesis/landing-soil-a.toml; do
  for refine in 1 2 4 8; do
    one=() all=() elements=0
    for _ in $(seq "$REPEAT"); do
      read -r elements t1 < <(wall "$scenario" "$refine" 1)
      read -r elements tn < <(wall "$scenario" "$refine" "$ALL")
      one+=("$t1") all+=("$tn")
    done
    /usr/bin/python3 -c '
import statistics, sys
name, refine, elements, n = sys.argv[1:5]
one = [float(v) for v in sys.argv[5:5 + int(n)]]
all_ = [float(v) for v in sys.argv[5 + int(n):]]
a, b = statistics.median(one), statistics.median(all_)
print(f"| `{name}` | {refine} | {elements} | {a:.3g} | {b:.3g} | {b / a:.2f} |")' \
      "$(basename "$scenario")" "$refine" "$elements" "$REPEAT" "${one[@]}" "${all[@]}"
  done
done
