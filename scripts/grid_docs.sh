#!/usr/bin/env bash
# Regenerates the figures and the convergence table of docs/grid-generation.md:
#   scripts/grid_docs.sh [path/to/wheelsoil]        (default build/release/wheelsoil)
# Writes docs/figures/grid-<example>.png and prints the Table 6.1 study (Markdown) to stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
wheelsoil=${1:-build/release/wheelsoil}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mkdir -p docs/figures
for grid in examples/grids/*.toml; do
  name=$(basename "$grid" .toml)
  "$wheelsoil" grid "$grid" -o "$out/$name" --no-plot >/dev/null
  /usr/bin/python3 scripts/plot_grid.py "$out/$name" -o "docs/figures/grid-$name.png" >/dev/null
done
"$wheelsoil" grid examples/grids/triangle.toml --convergence-table
