#!/usr/bin/env bash
# Builds paper/paper.pdf from paper/paper.typ, reading every number, table and figure from
# experiments/out. Needs typst (cargo install typst-cli --locked; its fonts are embedded).
# When the outputs that `screwkin reproduce` writes but does not commit (the figures, the
# comparison's times) are missing, it runs `cargo run --release -- reproduce` first.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v typst >/dev/null || { echo "typst is not installed: cargo install typst-cli --locked"; exit 1; }
if [ ! -f experiments/out/figures/convergence.png ] || [ ! -f experiments/out/ik_comparison_times.csv ]; then
  cargo run --release -q -- reproduce
fi
typst compile --root . paper/paper.typ paper/paper.pdf
echo "wrote paper/paper.pdf ($(stat -c %s paper/paper.pdf) bytes)"
