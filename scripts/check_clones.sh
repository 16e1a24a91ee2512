#!/usr/bin/env bash
# The clones of the kernels give the same bits (src/platform/multiversion.hpp). The program picks
# the widest clone that the processor has; under valgrind, which does not emulate AVX-512, it
# picks the AVX2 one. On a processor with AVX-512 this compares the AVX-512 clones with the AVX2
# ones: a landing on a grid above the parallel threshold, on two threads (the soil's team), must
# write the same history, contacts and surface byte for byte, and the vector-kernel tests, which
# hold the kernels to the scalar formulas bit for bit, must pass under valgrind too.
# Usage: scripts/check_clones.sh [BUILD_DIR] (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build/release}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
ARGS=(run scenarios/thesis/landing-soil-a.toml --overwrite -q --threads 2 --set output.figures=false
  --set output.vtk=false --set domain.packing_y=0 --set domain.nodes_x=121 --set domain.nodes_y=41
  --set solver.end_time=0.02 --set solver.hourglass=flanagan-belytschko
  --set solver.kinematics=updated-lagrangian)
# Both set: the program does not execute itself again (app/runtime_environment.hpp).
export OMP_WAIT_POLICY=PASSIVE GLIBC_TUNABLES=glibc.malloc.hugetlb=1
"$BUILD/wheelsoil" "${ARGS[@]}" -o "$OUT/native" 2>/dev/null
valgrind -q --tool=none "$BUILD/wheelsoil" "${ARGS[@]}" -o "$OUT/emulated" 2>/dev/null
for f in history.csv contacts.csv surface.csv; do
  cmp "$OUT/native/$f" "$OUT/emulated/$f"
done
valgrind -q --tool=none "$BUILD/wheelsoil_tests" --gtest_filter='VectorKernels.*' --gtest_brief=1
echo "check_clones: the native and the emulated clones agree"
