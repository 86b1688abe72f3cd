#!/usr/bin/env bash
# The performance report (issue 12) in one command: runs every bench in one session (the
# Lie groups, the scaling with chain length, the batch API, the IK methods, the thesis's
# timings, and screwkin beside ik-geo and the k crate), the non-timing facts (drift, operation
# counts, allocations), then writes experiments/out/performance.csv, performance.md,
# scaling.csv and figures/scaling.svg.
#
# Usage: bash benches/performance.sh   (about 10 minutes on 2 cores; needs python3, and cmake
# for the peers member's ik-geo). WARM and MEASURE (seconds, default 1 and 3) set criterion's
# warm-up and measurement time per bench.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v cmake >/dev/null; then
    echo "benches/performance.sh: cmake is needed for the peers member (ik-geo's nlopt); install it (apt-get install cmake)" >&2
    exit 1
fi
times=(--warm-up-time "${WARM:-1}" --measurement-time "${MEASURE:-3}")
# Start from an empty criterion folder, so that every figure of the report is of this run.
rm -rf target/criterion
cargo bench --bench lie_groups -- "${times[@]}"
cargo bench --bench scaling -- "${times[@]}"
cargo bench --bench ik_batch -- "${times[@]}"
cargo bench -p screwkin-experiments --bench ik_methods -- "${times[@]}"
cargo bench -p screwkin-experiments --bench thesis_timings -- "${times[@]}"
cargo bench -p screwkin-peers --bench subproblems_and_fk -- "${times[@]}"
mkdir -p target/performance
cargo run --release -q -p screwkin-experiments --example performance_facts >target/performance/facts.csv
python3 benches/scaling.py
python3 benches/performance.py
