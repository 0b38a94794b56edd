#!/usr/bin/env bash
# An interrupted bench loses nothing: records are appended as each match ends,
# and --resume plays only the missing ones and ends with exactly the summary of
# an uninterrupted run. Usage: resume_test.sh SOCCERBENCH
set -euo pipefail
bin="$1"
here="$(cd "$(dirname "$0")" && pwd)"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
args=(--matches 8 --duration 90 --mode truth --seed 3)
"$bin" bench "${args[@]}" --json --out "$dir/full.jsonl" > "$dir/full.json"
test "$(wc -l < "$dir/full.jsonl")" -eq 8
# 1. Kill a real run part-way (SIGKILL: no chance to clean up).
"$bin" bench "${args[@]}" --out "$dir/killed.jsonl" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ -f "$dir/killed.jsonl" ] && [ "$(wc -l < "$dir/killed.jsonl")" -ge 2 ] && break
  sleep 0.02
done
kill -9 "$pid" 2> /dev/null || true
wait "$pid" 2> /dev/null || true
done_before="$(wc -l < "$dir/killed.jsonl")"
echo "killed after $done_before of 8 matches"
# Without --resume an existing file is never overwritten.
set +e
"$bin" bench "${args[@]}" --out "$dir/killed.jsonl" > /dev/null 2> "$dir/err.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "exists; --resume continues it" "$dir/err.txt"
"$bin" bench "${args[@]}" --resume --out "$dir/killed.jsonl" --json > "$dir/resumed.json" 2> "$dir/resume.err"
grep -q "$done_before records kept, $((8 - done_before)) matches played" "$dir/resume.err"
diff "$dir/full.json" "$dir/resumed.json"
python3 "$here/jsonl.py" same "$dir/full.jsonl" "$dir/killed.jsonl"
# 2. A writer killed in the middle of a line: the half line is cut off and replayed.
head -c "$(( $(head -n 3 "$dir/full.jsonl" | wc -c) + 50 ))" "$dir/full.jsonl" > "$dir/cut.jsonl"
"$bin" bench "${args[@]}" --resume --out "$dir/cut.jsonl" --json > "$dir/cut.json" 2> "$dir/cut.err"
grep -q "3 records kept, 5 matches played" "$dir/cut.err"
diff "$dir/full.json" "$dir/cut.json"
# 3. Resuming with other settings is refused, naming the difference.
set +e
"$bin" bench "${args[@]}" --latency-ms 70 --resume --out "$dir/cut.jsonl" 2> "$dir/err.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "run.latency_ms: 70 vs 35" "$dir/err.txt"
echo "resume: the uninterrupted summary"
