#!/usr/bin/env bash
# Runs every libFuzzer program of a `fuzz` build for a bounded time each, starting
# from its seed corpus (tests/fuzz/corpus/<target>, read only: new inputs go to a
# temporary folder). A crash leaves its input in BUILD/artifacts/ and fails the run;
# keep it in tests/fuzz/regressions/<target>/ once fixed.
#
#   tools/fuzz.sh [BUILD_DIR (build/fuzz)] [SECONDS_PER_TARGET (20)] [TARGET...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/fuzz}"
secs="${2:-20}"
shift 2 || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  # Every target with a seed corpus (tests/fuzz/CMakeLists.txt builds one per corpus).
  for d in "$root"/tests/fuzz/corpus/*/; do targets+=("$(basename "$d")"); done
fi
mkdir -p "$build/artifacts"
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
failed=0
for t in "${targets[@]}"; do
  work="$(mktemp -d)"
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb: unbounded memory is a bug.
  if "$build/tests/fuzz/fuzz_$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" \
    "$work" "$root/tests/fuzz/corpus/$t" > "$build/artifacts/$t.log" 2>&1; then
    runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/artifacts/$t.log" | grep -o '[0-9]*$')"
    echo "fuzz: $t: ok, ${runs:-?} inputs in ${secs} s" >&2
  else
    echo "fuzz: $t: FAILED (log $build/artifacts/$t.log)" >&2
    grep -m5 -E "ERROR|SUMMARY|property violated|uncaught|Test unit written" "$build/artifacts/$t.log" >&2 || true
    failed=1
  fi
  rm -rf "$work"
done
exit "$failed"
