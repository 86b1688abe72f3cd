#!/usr/bin/env bash
# Profiles of the benches behind the performance goals that are not met (issue 12): for each
# criterion id below, `perf record` on the already-built bench binary (`--profile-time`,
# criterion's profiling mode: the routine in a loop, no analysis), then the 25 hottest
# symbols (self time) into experiments/out/profiles/<id>.txt. Run after
# benches/performance.sh (which builds the binaries); needs Debian's `perf` (linux-perf).
#
# Usage: bash benches/profile.sh   (about 3 minutes)
set -euo pipefail
cd "$(dirname "$0")/.."
command -v perf >/dev/null || { echo "benches/profile.sh: perf is needed (apt-get install linux-perf)" >&2; exit 1; }
out=experiments/out/profiles
mkdir -p "$out"
# The newest build of a bench binary.
binary() { ls -t target/release/deps/"$1"-* | grep -v '\.d$' | head -1; }
profile() { # bench-binary criterion-id file-name
    local bin data
    bin="$(binary "$1")"
    data="$(mktemp)"
    perf record -q -o "$data" "$bin" --bench "^$2\$" --profile-time 3 >/dev/null 2>&1
    {
        echo "# perf profile of criterion bench '$2' ($1), $(date -u +%Y-%m-%d): self time by symbol"
        perf report -i "$data" --no-children --stdio --percent-limit 0.5 2>/dev/null |
            grep -E '^ +[0-9]+\.[0-9]+%' | head -25 | sed -E 's/ +\[\.\] / /; s/  +/ /g' || true
    } >"$out/$3.txt"
    rm -f "$data"
    echo "wrote $out/$3.txt"
}
profile lie_groups "SO3 log/screwkin-nalgebra" so3_log
profile lie_groups "SO3 compose/screwkin-nalgebra" so3_compose
profile lie_groups "SE3 exp/screwkin-nalgebra" se3_exp
profile lie_groups "SE3 compose/screwkin-nalgebra" se3_compose
profile lie_groups "SE3 log/screwkin-nalgebra" se3_log
profile subproblems_and_fk "PK1/screwkin-nalgebra" pk1
profile subproblems_and_fk "PK2/screwkin-nalgebra" pk2
profile subproblems_and_fk "leg FK/screwkin-nalgebra" leg_fk
profile ik_methods "IK solve/qp-limits" qp_limits
profile thesis_timings "thesis 5/screwkin" walk
profile ik_methods "IK solve/closed-no-heap" closed_no_heap
# Missed in the run of 2026-12-18 09:23: SE(3)'s 32 products, and the batch fix-point's
# parallel run (the id is a regex: its parentheses escaped). SO(3) act and 32 products are
# not profiled: inlined whole into criterion's loop, their profile names only that loop.
profile lie_groups "SE3 compose x32/screwkin-nalgebra" se3_compose_x32
profile ik_batch "batch fix-point \\(no heap\\)/parallel" batch_fixpoint_parallel
# Missed in the run of 2026-12-21 19:30: the batch closed form's parallel run, and faer's
# Cholesky (damped least squares) at 320 columns, beside nalgebra's that the step takes
# there.
profile ik_batch "batch closed form \\(no heap\\)/parallel" batch_closed_form_parallel
profile scaling "crossover dls faer/n0320" dls_faer_320
profile scaling "crossover dls nalgebra/n0320" dls_nalgebra_320
# PK1 by part (peers/benches/pk1_parts.rs): criterion's medians, not a perf profile.
command -v cmake >/dev/null || { echo "benches/profile.sh: cmake is needed for the peers member (ik-geo's nlopt)" >&2; exit 1; }
cargo bench -q -p screwkin-peers --bench pk1_parts --no-run
rm -rf "target/criterion/PK1 parts"
"$(binary pk1_parts)" --bench --warm-up-time 1 --measurement-time 3 >/dev/null
python3 - "$out/pk1_parts.txt" <<'PY'
import datetime, glob, json, os, sys
rows = []
for d in glob.glob("target/criterion/PK1 parts/*/new"):
    name = json.load(open(os.path.join(d, "benchmark.json")))["function_id"]
    median = json.load(open(os.path.join(d, "estimates.json")))["median"]["point_estimate"]
    rows.append((median, name))
with open(sys.argv[1], "w") as f:
    day = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
    f.write(f"# PK1's time by part (peers/benches/pk1_parts.rs), {day}: criterion medians, ns, one run\n")
    for median, name in sorted(rows):
        f.write(f"{median:8.2f} {name}\n")
PY
echo "wrote $out/pk1_parts.txt"
