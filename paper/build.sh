#!/usr/bin/env bash
# Builds paper/paper.pdf from paper/paper.typ, reading every number, table and figure from
# experiments/out. Needs Typst 0.15: the command line (cargo install typst-cli --version 0.15.1
# --locked, about 9 minutes to build) or the same compiler from PyPI (pip install typst==0.15.2,
# a prebuilt wheel, seconds); both embed their fonts and give the same text.
# When the outputs that `screwkin reproduce` writes but does not commit (the figures, the
# comparison's times) are missing, it runs `cargo run --release -- reproduce` first.
set -euo pipefail
cd "$(dirname "$0")/.."
if command -v typst >/dev/null; then
  compile() { typst compile --root . "$1" "$2"; }
elif python3 -c "import typst" 2>/dev/null; then
  compile() { python3 -c 'import sys, typst; typst.compile(sys.argv[1], output=sys.argv[2], root=".")' "$1" "$2"; }
else
  echo "typst is not installed: cargo install typst-cli --version 0.15.1 --locked (or pip install typst==0.15.2)"
  exit 1
fi
if [ ! -f experiments/out/figures/convergence.png ] || [ ! -f experiments/out/ik_comparison_times.csv ]; then
  cargo run --release -q -- reproduce
fi
compile paper/paper.typ paper/paper.pdf
echo "wrote paper/paper.pdf ($(stat -c %s paper/paper.pdf) bytes)"
