#!/usr/bin/env bash
# Mutation testing of the library's core with cargo-mutants (install: cargo install
# cargo-mutants --locked). For each file, the mutants are run against the tests that cover it
# (test filters keep the run well under an hour here), and experiments/out/mutants.csv gets a
# row: file, scope, mutants, caught, missed, unviable, timeouts, excluded. The scope is `full`
# for a run over the whole file and `since <rev>` for a `--since` run; a run replaces the row
# of the same file and scope, or adds one (the `full` rows first, by file; then the partial
# runs' rows in the order they were added). Mutants listed in .cargo/mutants.toml
# (exclude_re, each with its one-line reason) are not generated.
#
#   bash experiments/mutants.sh                  # every file of the core
#   bash experiments/mutants.sh src/twist.rs     # one file
#   bash experiments/mutants.sh --recheck src/chain.rs   # only the mutants the last full run
#                                                # of the file missed (after adding tests)
#   MUTANTS_SUMMARY_ONLY=1 bash experiments/mutants.sh --recheck FILES   # rewrite the rows
#                                                # from the outcomes already on disk
#   bash experiments/mutants.sh --since 605de6d FILES   # only the mutants of lines changed
#                                                # since that commit (cargo-mutants --in-diff);
#                                                # rows of scope `since 605de6d`
#   bash experiments/mutants.sh --recheck --since 605de6d FILES   # of those, the ones missed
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
    src/lie/*) echo "--test lie_group_laws --test dual_jacobians --test exact_laws --test field_laws --test log_near_pi --test nalgebra_conversions --test law_suite_bites --test coefficients --test matrix_defaults --test so3_constructors --test invalid_input" ;;
    src/twist.rs|src/twist/exp.rs) echo "--lib --test twist --test exact_laws --test chain" ;;
    # subproblems.rs: its unit tests (--lib) check wrap_by_one_turn against the formula it replaced.
    src/subproblems.rs) echo "--lib --test subproblems --test exact_laws --test invalid_input" ;;
    src/chain.rs) echo "--lib --test chain --test biped_walk --test dual_jacobians --test exact_laws --test field_laws --test invalid_input" ;;
    src/robonova/closed_form.rs) echo "--lib --test no_heap_ik --test baselines --test full_leg --test dual_jacobians --test no_panic" ;;
    src/ik/closed_form/mod.rs) echo "--lib --test ik_interface --test no_heap_ik --test baselines --test urdf --test no_panic --test real_robot_closed_forms" ;;
    src/ik/closed_form/srs.rs|src/ik/closed_form/three_joint.rs) echo "--test real_robot_closed_forms --test no_panic" ;;
    src/robonova/thesis_ik.rs) echo "--test thesis_algorithms --test no_heap_ik --test baselines --test no_panic" ;;
    src/ik/solver.rs|src/ik/method.rs|src/ik/task.rs|src/ik/restarts.rs) echo "--lib --test restarts --test ik_interface --test baselines --test full_leg --test urdf --test ik_harness --test no_panic --test batch" ;;
    src/testing/ik_harness.rs) echo "--test ik_harness --test ik_interface" ;;
    src/backend/scalar.rs|src/backend/dual.rs) echo "--test scalar_defaults --test dual_jacobians --test field_laws --test exact_laws --test chain" ;;
    src/ik/mod.rs) echo "--lib --test ik_interface --test no_heap_ik --test baselines --test ik_harness --test full_leg --test thesis_algorithms --test no_panic --test no_alloc" ;;
    src/ik/newton.rs) echo "--test ik_interface --test baselines --test full_leg --test restarts" ;;
    # qp.rs's step solver is checked by its own unit test (--lib) and the SQP through these.
    src/ik/qp.rs) echo "--lib --test baselines --test full_leg --test ik_harness --test urdf --test no_panic" ;;
    # dense.rs's solves are checked by its own unit tests (--lib) and through Newton and DLS.
    src/backend/dense.rs) echo "--lib --test baselines" ;;
    src/backend/faer_backend.rs) echo "--test backend_agreement --test lie_group_laws --test subproblems" ;;
    src/testing/allocations.rs) echo "--test no_alloc" ;;
    src/validate.rs) echo "--lib --test invalid_input --test no_panic --test chain" ;;
    *) echo "" ;;
  esac
}

all_filters() {
  for f in "${files[@]}"; do tests_for "$f"; done | tr ' ' '\n' | grep -v '^--test$' | grep -v '^$' | sort -u
}

recheck=false
since=""
while [ $# -gt 0 ]; do
  case "$1" in
    --recheck) recheck=true; shift ;;
    --since) since=$(git rev-parse --short "${2:?--since needs a commit}"); shift 2 ;;
    --*) echo "experiments/mutants.sh: unknown option $1" >&2; exit 1 ;;
    *) break ;;
  esac
done
files=("$@")
if [ ${#files[@]} -eq 0 ]; then
  files=(src/lie/coefficients.rs src/lie/matrix.rs src/lie/mod.rs src/lie/so3.rs src/lie/se3_tangent.rs src/lie/se3.rs src/lie/convert.rs src/twist.rs src/twist/exp.rs src/subproblems.rs src/chain.rs)
fi
# Every exclusion of .cargo/mutants.toml names one mutant by file, line and column: after an
# edit moves the code, an exclusion may name a line where no such mutant is, and its mutant
# runs again (2026-12-18: two of them had gone stale). So each must match at least one of
# the mutants cargo-mutants would generate without the config.
stale=$(cargo mutants --no-config --list 2>/dev/null | python3 -c '
import re, sys, tomllib
names = sys.stdin.read().splitlines()
for pattern in tomllib.load(open(".cargo/mutants.toml", "rb")).get("exclude_re", []):
    if not any(re.search(pattern, name) for name in names):
        print(pattern)
')
if [ -n "$stale" ]; then
  echo "experiments/mutants.sh: exclusions in .cargo/mutants.toml that match no mutant (update their line:column):" >&2
  echo "$stale" >&2
  exit 1
fi
# The one table of results (its header checked before the long build below).
out=experiments/out/mutants.csv
scope=full
[ -z "$since" ] || scope="since $since"
header="file,scope,mutants,caught,missed,unviable,timeouts,excluded"
if [ ! -f "$out" ]; then
  echo "$header" > "$out"
elif [ "$(head -1 "$out")" != "$header" ]; then
  echo "experiments/mutants.sh: $out does not start with the header $header" >&2
  exit 1
fi
# A mutant that fails a proptest makes proptest save its seed beside the test
# (tests/*.proptest-regressions, and proptest-regressions/ for the library's unit tests):
# those are the mutants' failures, not the code's, so the
# ones this run creates or changes are put back when it ends (the ones there before stay).
regressions_before=$(git status --porcelain -uall -- 'tests/*.proptest-regressions' 'proptest-regressions')
restore_regressions() {
  git status --porcelain -uall -- 'tests/*.proptest-regressions' 'proptest-regressions' | while IFS= read -r entry; do
    grep -qxF "$entry" <<<"$regressions_before" && continue
    name="${entry:3}"
    case "$entry" in
      '??'*) rm -f "$name" ;;
      *) git checkout -q -- "$name" ;;
    esac
  done
  rmdir proptest-regressions 2>/dev/null || true
}
trap restore_regressions EXIT
# Build every test target once with the mutants profile, and check they pass unmutated.
# shellcheck disable=SC2046
# (With the flags cargo-mutants builds with, --cap-lints=warn, so that nothing is rebuilt.)
CARGO_ENCODED_RUSTFLAGS="--cap-lints=warn" cargo test --package screwkin --profile mutants -q \
  $(all_filters | sed 's/^/--test /; s/^--test --lib$/--lib/') >/dev/null
for f in "${files[@]}"; do
  dir="mutants.out/$(echo "$f" | tr '/' '_')"
  diff_args=()
  if [ -n "$since" ]; then
    dir="mutants.out/since_$since/$(echo "$f" | tr '/' '_')"
    mkdir -p "$dir"
    git diff "$since" -- "$f" > "$dir.diff"
    diff_args=("--in-diff=$dir.diff")
  fi
  run="$dir/mutants.out"
  select=()
  if $recheck; then
    [ -f "$dir/missed.txt" ] || { echo "$f: no full run to recheck (mutants.out/ is missing)"; exit 1; }
    [ -n "${MUTANTS_SUMMARY_ONLY:-}" ] || rm -rf "$dir/recheck"
    mkdir -p "$dir/recheck"
    run="$dir/recheck/mutants.out"
    # One --re per missed mutant: its description without the line and column.
    while IFS= read -r name; do
      select+=("--re=$(python3 -c 'import re, sys; print(re.escape(sys.argv[1].split(": ", 1)[1]))' "$name")")
    done < "$dir/missed.txt"
    out_dir="$dir/recheck"
  else
    rm -rf "$dir"; mkdir -p "$dir"; out_dir="$dir"
  fi
  # The filters go to every cargo invocation (-C), so that each mutant builds only the test
  # targets that run on it. (A recheck with nothing missed only rewrites the file's row.)
  # shellcheck disable=SC2046
  [ "$recheck" = true ] && { [ ! -s "$dir/missed.txt" ] || [ -n "${MUTANTS_SUMMARY_ONLY:-}" ]; } || cargo mutants --package screwkin --file "$f" --output "$out_dir" --no-shuffle --in-place \
    --profile mutants --cap-lints true --baseline skip --timeout 60 --build-timeout 600 \
    "${select[@]}" "${diff_args[@]}" $(tests_for "$f" | sed 's/--test /-C=--test -C=/g; s/--lib/-C=--lib/g') >/dev/null 2>&1 || true
  # The mutants .cargo/mutants.toml excludes: listed without the configuration, not with it.
  comm -23 <(cargo mutants --list --no-config --file "$f" "${diff_args[@]}" 2>/dev/null | sort) \
    <(cargo mutants --list --file "$f" "${diff_args[@]}" 2>/dev/null | sort) > "$dir/excluded.txt"
  python3 - "$f" "$dir" "$out" "$recheck" "$scope" <<'PY'
import json, re, sys, pathlib
f, d, out, recheck, scope = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3], sys.argv[4] == "true", sys.argv[5]
excluded_names = [l for l in (d / "excluded.txt").read_text().splitlines() if l]
excluded = len(excluded_names)

def outcomes(run):
    if not (run / "outcomes.json").exists():
        return  # a file with no mutants at all (cargo-mutants writes no outcomes)
    data = json.loads((run / "outcomes.json").read_text())
    for o in data["outcomes"]:
        if isinstance(o.get("scenario"), dict) and "Mutant" in o["scenario"]:
            yield o["scenario"]["Mutant"]["name"], o["summary"]

full = list(outcomes(d / "mutants.out"))
counts = {"CaughtMutant": 0, "MissedMutant": 0, "Unviable": 0, "Timeout": 0}
for _, s in full:
    counts[s] = counts.get(s, 0) + 1
missed = [n for n, s in full if s == "MissedMutant"]
if recheck:
    # The full run's missed mutants, tested again: caught now, still missed, or excluded
    # (not generated any more, listed in .cargo/mutants.toml).
    rerun = d / "recheck" / "mutants.out"
    again = list(outcomes(rerun)) if rerun.exists() else []
    again += [(n, "Excluded") for n in excluded_names]
    by_name = dict(again)

    def line(n):
        return int(re.match(r"[^:]+:(\d+):", n).group(1))

    def status(n):
        # The same mutant by name (file:line:col: description); when the code moved, the
        # mutant with the same description nearest the old line (its outcome, or excluded).
        if n in by_name:
            return by_name[n]
        desc = n.split(": ", 1)[1]
        same = [(abs(line(m) - line(n)), st) for m, st in again if m.split(": ", 1)[1] == desc]
        return min(same)[1] if same else "MissedMutant"

    counts["MissedMutant"] = 0
    still = []
    for n in missed:
        s = status(n)
        counts[s] = counts.get(s, 0) + 1
        if s == "MissedMutant":
            still.append(n)
    missed = still
total = sum(v for k, v in counts.items() if k != "Excluded")
(d / ("recheck/missed.txt" if recheck else "missed.txt")).write_text("\n".join(missed) + ("\n" if missed else ""))
# One row per file and scope: replaced where it stands, else the full runs' rows kept sorted by
# file at the top and a partial run's row put after the last of its scope (or at the end).
header, *rows = pathlib.Path(out).read_text().splitlines()
row = f'{f},{scope},{total},{counts["CaughtMutant"]},{counts["MissedMutant"]},{counts["Unviable"]},{counts["Timeout"]},{excluded}'
key = lambda r: tuple(r.split(",", 2)[:2])
if any(key(r) == (f, scope) for r in rows):
    rows = [row if key(r) == (f, scope) else r for r in rows]
elif scope == "full":
    rows.append(row)
else:
    last = max((i for i, r in enumerate(rows) if key(r)[1] == scope), default=len(rows) - 1)
    rows.insert(last + 1, row)
full_rows = sorted(r for r in rows if key(r)[1] == "full")
rows = full_rows + [r for r in rows if key(r)[1] != "full"]
pathlib.Path(out).write_text("\n".join([header] + rows) + "\n")
print(f'{f} ({scope}): {total} mutants, {counts["CaughtMutant"]} caught, {counts["MissedMutant"]} missed, {counts["Unviable"]} unviable, {counts["Timeout"]} timeouts, {excluded} excluded')
PY
done
