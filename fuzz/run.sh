#!/usr/bin/env bash
# Fuzzes the command line, the public constructors and the URDF reader for a bounded time each and writes
# experiments/out/robustness.md (executions, coverage, crashes). Crashes found are copied
# to fuzz/regressions/<target>/, which experiments/tests/fuzz_regressions.rs replays.
# Usage: bash fuzz/run.sh [SECONDS_PER_TARGET]   (default 120; needs the nightly toolchain)
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-120}"
command -v cargo-fuzz >/dev/null 2>&1 || cargo install cargo-fuzz --locked
report=../experiments/out/robustness.md
rows=""
for target in cli constructors urdf; do
  mkdir -p "corpus/$target" "regressions/$target"
  [ -d "seeds/$target" ] && cp -n seeds/"$target"/* "corpus/$target/" 2>/dev/null || true
  # The URDF seeds are written from the example robots, as fuzz_urdf reads its input.
  if [ -f "seeds/$target.txt" ]; then
    grep -v '^#' "seeds/$target.txt" | while read -r file base tip; do
      { echo "$base $tip"; cat "../experiments/robots/$file"; } >"corpus/$target/seed_${base}_${tip}"
    done
  fi
  cp -n regressions/"$target"/* "corpus/$target/" 2>/dev/null || true
  log="$(mktemp)"
  set +e
  cargo +nightly fuzz run "$target" "corpus/$target" -- \
    -max_total_time="$seconds" -close_fd_mask=3 -print_final_stats=1 >"$log" 2>&1
  status=$?
  set -e
  runs="$(grep -Eo 'Done [0-9]+ runs' "$log" | grep -Eo '[0-9]+' | tail -1 || true)"
  [ -n "$runs" ] || runs="$(grep -Eo '^#[0-9]+' "$log" | tail -1 | tr -d '#' || echo 0)"
  cov="$(grep -Eo 'cov: [0-9]+' "$log" | tail -1 | grep -Eo '[0-9]+' || echo 0)"
  crashes=0
  for a in artifacts/"$target"/crash-* artifacts/"$target"/oom-* artifacts/"$target"/timeout-*; do
    [ -e "$a" ] || continue
    crashes=$((crashes + 1))
    cp "$a" "regressions/$target/"
  done
  rows="$rows| \`$target\` | $seconds | $runs | $cov | $crashes | $status |"$'\n'
  rm -f "$log"
done
{
  echo "# Robustness: fuzzing the command line, the public constructors and the URDF reader"
  echo
  echo "Measured by \`bash fuzz/run.sh $seconds\` (cargo-fuzz, libFuzzer, nightly toolchain): each"
  echo "target runs for the time given, from the seeds in \`fuzz/seeds/\` and every input kept in"
  echo "\`fuzz/regressions/\`. A crash is a panic, an exit code other than 0, 1 or 2 (\`cli\`: the"
  echo "command line in process, arguments split on NUL, \`reproduce\` and \`plot\` left out), or a"
  echo "non-finite number in an \`Ok\` (\`constructors\`: SO(3)/SE(3)/twist constructors, PK1, PK3,"
  echo "a chain of up to five joints and the thesis's IK methods on it, on arbitrary bit patterns;"
  echo "\`urdf\`: a URDF file and the chain between two of its links, from the example robots: also"
  echo "an error message holding a control character, or a built chain whose pose at 0.1 is not finite)."
  echo "Crashes are copied to \`fuzz/regressions/<target>/\` and replayed by"
  echo "\`experiments/tests/fuzz_regressions.rs\` in \`cargo test\`. The counts change from run to run"
  echo "(they are measured, not compared in CI)."
  echo
  echo "| target | seconds | executions | coverage (edges) | crashes | libFuzzer exit |"
  echo "|---|---:|---:|---:|---:|---:|"
  printf "%s" "$rows"
  echo
  echo "Beside the fuzzers, \`cargo test\` runs \`tests/no_panic.rs\` (every public function that"
  echo "takes a chain, a joint index, a twist, a matrix or a target, on chains of 0 to 8 joints"
  echo "with degenerate and non-finite axes and huge and tiny numbers) and"
  echo "\`experiments/tests/cli_robustness.rs\` (300 random malformed invocations of the binary,"
  echo "each a process: no exit 101, one line on stderr, no null or NaN in JSON)."
} >"$report"
echo "wrote $report"
