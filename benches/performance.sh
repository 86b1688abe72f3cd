#!/usr/bin/env bash
# The performance report (issue 12) in one command: runs every bench in one session (the
# Lie groups, the scaling with chain length, the batch API, the IK methods, the thesis's
# timings, and screwkin beside ik-geo and the k crate), the non-timing facts (drift, operation
# counts, allocations), then writes experiments/out/performance.csv, performance.md,
# scaling.csv and figures/scaling.svg.
#
# The benches whose goals are ratios against a peer in the same run (the Lie groups against
# nalgebra, the subproblems and the leg's FK against ik-geo and the k crate, and since
# 2026-12-18 the batch speed-ups, the IK methods' ratios and faer's dense solves beside
# nalgebra's) run ROUNDS times (default 4),
# one after the other; in the first two, each group's members (screwkin and its peers doing
# the same job) run back to back, in the reverse order on even rounds. Each round's criterion
# results are kept under target/performance/rounds/<k>, and the report takes, for each of their ratios, the median of
# the rounds' same-run ratios and shows their range. On a shared machine whose speed drifts
# between benches a few seconds apart, one run's ratio moves by tens of percent (2026-12-17,
# leg FK against the k crate: 0.285, 0.469 and 0.284 in three runs of a minute each).
#
# Usage: bash benches/performance.sh   (about 38 minutes on 2 cores with 4 rounds, 2026-12-18;
# needs python3, and cmake for the peers member's ik-geo). WARM and MEASURE (seconds, default 1 and 3) set criterion's
# warm-up and measurement time per bench; ROUNDS the number of rounds.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v cmake >/dev/null; then
    echo "benches/performance.sh: cmake is needed for the peers member (ik-geo's nlopt); install it (apt-get install cmake)" >&2
    exit 1
fi
times=(--warm-up-time "${WARM:-1}" --measurement-time "${MEASURE:-3}")
rounds="${ROUNDS:-4}"
if ! [[ "$rounds" =~ ^[1-9][0-9]*$ ]]; then
    echo "benches/performance.sh: ROUNDS must be a whole number, at least 1 (got '$rounds')" >&2
    exit 1
fi
# Start from an empty criterion folder, so that every figure of the report is of this run.
rm -rf target/criterion target/performance/rounds
for round in $(seq 1 "$rounds"); do
    # Each group's members run back to back; on even rounds in the reverse order
    # (benches/support/paired.rs), so that a drift within a group favours neither side.
    reverse=$(( round % 2 == 0 ))
    SCREWKIN_BENCH_REVERSE=$reverse cargo bench --bench lie_groups -- "${times[@]}"
    SCREWKIN_BENCH_REVERSE=$reverse cargo bench -p screwkin-peers --bench subproblems_and_fk -- "${times[@]}"
    # The batch speed-ups and the IK methods' ratios (closed form / fix-point, QP / DLS):
    # their members run one after the other within their group, in one order.
    cargo bench --bench ik_batch -- "${times[@]}"
    cargo bench -p screwkin-experiments --bench ik_methods -- "${times[@]}"
    # faer's dense solves beside nalgebra's (the scaling bench's groups `scaling pinv faer` /
    # `nalgebra`, `scaling dls faer` / `nalgebra` and `crossover ...`, 5 to 1280 columns; not
    # the IK groups such as `scaling dls`): the crossover constants' rows, whose one-run ratio
    # near the crossover moved between 0.96 and 1.44 from run to run (2026-12-16 to 12-18,
    # 6 x 80 SVD).
    cargo bench --bench scaling -- "${times[@]}" '^(scaling|crossover) (pinv|dls) (nalgebra|faer)/'
    mkdir -p "target/performance/rounds/$round"
    cp -r target/criterion/. "target/performance/rounds/$round/"
done
# The rest of the scaling bench once (its dense solves ran in the rounds).
cargo bench --bench scaling -- "${times[@]}" '^scaling (fk|space jacobian|newton|dls|qp)/'
cargo bench -p screwkin-experiments --bench thesis_timings -- "${times[@]}"
mkdir -p target/performance
cargo run --release -q -p screwkin-experiments --example performance_facts >target/performance/facts.csv
python3 benches/scaling.py
python3 benches/performance.py
