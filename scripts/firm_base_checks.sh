#!/usr/bin/env bash
# The firm base's checks of docs/model.md 4.5 with the numbers they print: the strip load that comes
# to rest, the settlements against the deeper fixed domain (the 0.4 m strip's ratios that model.md
# quotes) and the echo against |R| = 1/sqrt(1 + 4 (w/w_c)^2). Needs `make build`.
set -euo pipefail
cd "$(dirname "$0")/.."
./build/release/wheelsoil_tests --gtest_filter='FirmBase.*'
