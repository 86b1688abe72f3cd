#!/usr/bin/env bash
# Runs every machine proof listed by the lemmas in proofs/lemmas/ (sympy, Z3, Gappa) and fails
# if one does not pass. Needs python3 with sympy and z3-solver, and gappa (Debian `gappa`).
# tests/lemmas.rs checks that every proof a lemma names is run here. Writes
# experiments/out/proofs.csv (script, tool, checks passed, checks failed), which the paper
# reads.
set -euo pipefail
export PYTHONDONTWRITEBYTECODE=1
cd "$(dirname "$0")/.."
status=0
out=experiments/out/proofs.csv
log=$(mktemp)
trap 'rm -f "$log"' EXIT
echo "script,tool,passed,failed" > "$out.tmp"
for script in \
    proofs/sympy/rodrigues.py \
    proofs/sympy/point_on_axis.py \
    proofs/sympy/pk1.py \
    proofs/sympy/pk2.py \
    proofs/sympy/virtual_joint.py \
    proofs/sympy/nonrecursive.py \
    proofs/z3/polynomial_lemmas.py \
    proofs/gappa/generate.py \
    proofs/series_coefficients.py; do
    echo "== $script"
    if ! python3 "$script" | tee "$log"; then
        echo "FAILED: $script"
        status=1
    fi
    case "$script" in
        */z3/*) tool=Z3 ;;
        */gappa/*) tool=Gappa ;;
        *) tool=sympy ;;
    esac
    echo "$script,$tool,$(grep -c '^ok ' "$log" || true),$(grep -c '^FAIL ' "$log" || true)" >> "$out.tmp"
done
mv "$out.tmp" "$out"
exit $status
