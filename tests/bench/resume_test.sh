#!/usr/bin/env bash
# An interrupted bench loses nothing: records are appended as each match ends,
# and --resume plays only the missing ones and ends with exactly the summary of
# an uninterrupted run; a file of another build is continued only with
# --allow-mixed-builds (the summary lists the builds), one of another CPU always.
# Usage: resume_test.sh SOCCERBENCH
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
# 4. A file of another build (its commit edited) is not continued, and is left as it was ...
py() { python3 "$here/jsonl.py" "$@"; }
head -n 7 "$dir/full.jsonl" > "$dir/seven.jsonl"
py setrun "$dir/seven.jsonl" build.commit '"0000000000000000000000000000000000000000"' > "$dir/other.jsonl"
cp "$dir/other.jsonl" "$dir/other.before"
set +e
"$bin" bench "${args[@]}" --resume --out "$dir/other.jsonl" 2> "$dir/err.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "other.jsonl:1: record of a different build than this build (run.build.commit: .* vs \"0\{40\}\"); --allow-mixed-builds accepts it" "$dir/err.txt"
cmp "$dir/other.jsonl" "$dir/other.before"
# ... unless --allow-mixed-builds: the missing match is played and the summary lists both builds.
"$bin" bench "${args[@]}" --resume --allow-mixed-builds --out "$dir/other.jsonl" --json > "$dir/mixed.json" 2> /dev/null
python3 - "$dir/full.json" "$dir/mixed.json" "$dir/full.jsonl" <<'PY'
import json, sys
full, mixed = (json.load(open(p)) for p in sys.argv[1:3])
this = json.loads(open(sys.argv[3]).readline())["run"]["build"]
assert mixed.pop("mixed_builds") is True and mixed.pop("builds") == [this, dict(this, commit="0" * 40)], mixed
assert mixed == full, (mixed, full)
PY
# 5. Another CPU's file is continued as this run's.
py setrun "$dir/seven.jsonl" cpu.model '"Other CPU"' > "$dir/cpu.jsonl"
"$bin" bench "${args[@]}" --resume --out "$dir/cpu.jsonl" --json > "$dir/cpu.json" 2> /dev/null
diff "$dir/full.json" "$dir/cpu.json"
echo "resume: the uninterrupted summary"
