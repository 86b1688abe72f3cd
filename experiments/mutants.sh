#!/usr/bin/env bash
# Mutation testing of the library's core with cargo-mutants (install: cargo install
# cargo-mutants --locked). For each file, the mutants are run against the tests that cover it
# (test filters keep the run well under an hour here), and experiments/out/mutants.csv gets a
# row: file, mutants, caught, missed, unviable, timeouts. Mutants listed in
# .cargo/mutants.toml (exclude_re, each with its one-line reason) are not generated.
#
#   bash experiments/mutants.sh                  # every file of the core
#   bash experiments/mutants.sh src/twist.rs     # one file
#
# The missed mutants of each file are listed in mutants.out/<file>/missed.txt: each is a
# missing test (or, if it is equivalent, an exclusion to add with its reason).
#
# The mutants are built in place (cargo-mutants --in-place), in this checkout's target
# directory with the `mutants` profile (Cargo.toml: the test profile without debug
# information), so that each mutant is an incremental build of the library. Do not edit the
# sources while it runs; it restores every file when it ends (check `git status`).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v cargo-mutants >/dev/null || { echo "cargo-mutants is not installed: cargo install cargo-mutants --locked"; exit 1; }

# The tests that exercise each file (integration test targets of the screwkin package). The
# library's unit tests (`--lib`) are left out: they would compile the library a second time
# for every mutant, and the integration tests cover what they check.
tests_for() {
  case "$1" in
    src/lie/*) echo "--test lie_group_laws --test dual_jacobians --test exact_laws --test field_laws --test log_near_pi --test nalgebra_conversions --test law_suite_bites --test coefficients --test matrix_defaults" ;;
    src/twist.rs) echo "--test twist --test exact_laws --test chain" ;;
    src/subproblems.rs) echo "--test subproblems --test exact_laws --test invalid_input" ;;
    src/chain.rs) echo "--test chain --test biped_walk --test dual_jacobians --test exact_laws --test field_laws --test invalid_input" ;;
    *) echo "" ;;
  esac
}

all_filters() {
  for f in "${files[@]}"; do tests_for "$f"; done | tr ' ' '\n' | grep -v '^--test$' | grep -v '^$' | sort -u
}

files=("$@")
if [ ${#files[@]} -eq 0 ]; then
  files=(src/lie/coefficients.rs src/lie/matrix.rs src/lie/mod.rs src/lie/so3.rs src/lie/se3_tangent.rs src/lie/se3.rs src/lie/convert.rs src/twist.rs src/subproblems.rs src/chain.rs)
fi
# Build every test target once with the mutants profile, and check they pass unmutated.
# shellcheck disable=SC2046
# (With the flags cargo-mutants builds with, --cap-lints=warn, so that nothing is rebuilt.)
CARGO_ENCODED_RUSTFLAGS="--cap-lints=warn" cargo test --package screwkin --profile mutants -q \
  $(all_filters | sed 's/^/--test /; s/^--test --lib$/--lib/') >/dev/null
out=experiments/out/mutants.csv
[ -f "$out" ] || echo "file,mutants,caught,missed,unviable,timeouts" > "$out"
for f in "${files[@]}"; do
  dir="mutants.out/$(echo "$f" | tr '/' '_')"
  rm -rf "$dir"; mkdir -p "$dir"
  # shellcheck disable=SC2046
  # The filters go to every cargo invocation (-C), so that each mutant builds only the test
  # targets that run on it.
  # shellcheck disable=SC2046
  cargo mutants --package screwkin --file "$f" --output "$dir" --no-shuffle --in-place \
    --profile mutants --cap-lints true --baseline skip --timeout 60 --build-timeout 600 \
    $(tests_for "$f" | sed 's/--test /-C=--test -C=/g') >/dev/null 2>&1 || true
  python3 - "$f" "$dir" "$out" <<'PY'
import json, sys, pathlib
f, d, out = sys.argv[1:4]
data = json.loads((pathlib.Path(d) / "mutants.out" / "outcomes.json").read_text())
counts = {"CaughtMutant": 0, "MissedMutant": 0, "Unviable": 0, "Timeout": 0}
missed = []
for o in data["outcomes"]:
    if not isinstance(o.get("scenario"), dict) or "Mutant" not in o["scenario"]:
        continue
    s = o["summary"]
    counts[s] = counts.get(s, 0) + 1
    if s == "MissedMutant":
        missed.append(o["scenario"]["Mutant"]["name"])
total = sum(counts.values())
(pathlib.Path(d) / "missed.txt").write_text("\n".join(missed) + ("\n" if missed else ""))
rows = [l for l in pathlib.Path(out).read_text().splitlines() if not l.startswith(f + ",")]
rows.append(f'{f},{total},{counts["CaughtMutant"]},{counts["MissedMutant"]},{counts["Unviable"]},{counts["Timeout"]}')
pathlib.Path(out).write_text("\n".join([rows[0]] + sorted(rows[1:])) + "\n")
print(f'{f}: {total} mutants, {counts["CaughtMutant"]} caught, {counts["MissedMutant"]} missed, {counts["Unviable"]} unviable, {counts["Timeout"]} timeouts')
PY
done
