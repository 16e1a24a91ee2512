#!/usr/bin/env bash
# Fuzzes the scenario reader and the unit parser (fuzz/fuzz_scenario.cpp) for a bounded time.
#   bash scripts/fuzz.sh [SECONDS]     (default 60)
# Builds build/fuzz with clang (libFuzzer, ASan, UBSan) and runs on a copy of the committed seed
# corpus fuzz/corpus/scenario, so a run never grows the corpus in the repository. A crash leaves
# its input in build/fuzz/artifacts/ and fails the script: turn it into a regression test in
# tests/scenario/test_fuzz_regressions.cpp (and, once fixed, add the input to the corpus by hand).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build=build/fuzz

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DWHEELSOIL_FUZZ=ON -DWHEELSOIL_BENCHMARKS=OFF -DWHEELSOIL_WERROR="${WHEELSOIL_WERROR:-OFF}" >/dev/null
cmake --build "$build" --target wheelsoil_fuzz_scenario

work="$build/corpus-scenario"
rm -rf "$work"
mkdir -p "$work" "$build/artifacts"
cp fuzz/corpus/scenario/* "$work"/

echo "fuzz.sh: wheelsoil_fuzz_scenario for ${seconds} s on a copy of fuzz/corpus/scenario"
"$build/fuzz/wheelsoil_fuzz_scenario" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=8192 -dict=fuzz/scenario.dict -print_final_stats=1 -artifact_prefix="$build/artifacts/" "$work"
