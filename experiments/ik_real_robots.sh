#!/usr/bin/env bash
# The real-robot IK comparison, both sides in one run: writes experiments/out/ik_real_robots.csv,
# experiments/out/ik_real_robots.md and experiments/out/ik_real_robots.svg (the figure).
#
#   experiments/ik_real_robots.sh            # 1000 targets per robot, seed 0
#   SAMPLES=200 SEED=3 experiments/ik_real_robots.sh
#
# 1. `screwkin ik-real-robots --targets-only` writes each robot's targets (robots.csv) to a
#    work folder; 2. TRAC-IK (peers/trac_ik/bench.py, in a virtual environment it creates
#    when missing, at $SCREWKIN_PEER_VENV or ~/.cache/screwkin/trac_ik_venv, from
#    peers/trac_ik/requirements.txt) answers them and runs KDL's FK on them; 3. the report
#    judges both sides with screwkin's FK and the URDF limits. Needs CPython 3.11 (pytracik's
#    wheel) and the network once, for the environment.
set -euo pipefail
cd "$(dirname "$0")/.."
SAMPLES=${SAMPLES:-1000}
SEED=${SEED:-0}
VENV=${SCREWKIN_PEER_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/screwkin/trac_ik_venv}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cargo build --release -p screwkin-experiments
BIN=target/release/screwkin
"$BIN" ik-real-robots --work "$WORK" --samples "$SAMPLES" --seed "$SEED" --targets-only
if [ ! -x "$VENV/bin/python" ]; then
    PY=$(command -v python3.11 || command -v python3)
    "$PY" -m venv "$VENV"
    "$VENV/bin/pip" install --quiet -r peers/trac_ik/requirements.txt
fi
for dir in "$WORK"/*/; do
    IFS=, read -r urdf base tip < <(tail -n 1 "$dir/robot.csv")
    echo "ik_real_robots.sh: TRAC-IK on $(basename "$dir")" >&2
    "$VENV/bin/python" peers/trac_ik/bench.py "$urdf" "$base" "$tip" "$dir/targets.csv" "$dir"
done
"$BIN" ik-real-robots --work "$WORK" --samples "$SAMPLES" --seed "$SEED" --out experiments/out
