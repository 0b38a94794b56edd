#!/usr/bin/env bash
# A benchmark split into 2 shards and merged gives exactly the summary and the
# records (minus "timing") of one run; --jobs 2 gives those of --jobs 1; shards
# hold whole swapped pairs; merge refuses records of another run, and with matches
# missing exits 1 unless --partial (then the summary says "partial"); records of another
# build (run.build) are refused unless --allow-mixed-builds, of another CPU taken. Usage: shard_merge_test.sh SOCCERBENCH MODE DURATION_S
set -euo pipefail
bin="$1"
mode="$2"
duration="$3"
here="$(cd "$(dirname "$0")" && pwd)"
py() { python3 "$here/jsonl.py" "$@"; }
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
args=(--matches 4 --duration "$duration" --mode "$mode" --seed 5)
"$bin" bench "${args[@]}" --json --out "$dir/all.jsonl" > "$dir/one.json"
"$bin" bench "${args[@]}" --shard 0/2 --out "$dir/s0.jsonl" > /dev/null
"$bin" bench "${args[@]}" --shard 1/2 --out "$dir/s1.jsonl" > /dev/null
"$bin" merge "$dir/s1.jsonl" "$dir/s0.jsonl" --json > "$dir/merged.json"
diff "$dir/one.json" "$dir/merged.json"
# Pairs stay together: shard 0 of 2 holds matches 0 and 1.
test "$(py indices "$dir/s0.jsonl")" = "0 1"
test "$(py indices "$dir/s1.jsonl")" = "2 3"
# Two jobs give the same summary and records as one.
"$bin" bench "${args[@]}" --jobs 2 --json --out "$dir/j2.jsonl" > "$dir/two.json"
diff "$dir/one.json" "$dir/two.json"
py same "$dir/all.jsonl" "$dir/j2.jsonl"
py same "$dir/all.jsonl" <(cat "$dir/s0.jsonl" "$dir/s1.jsonl")
# The complete merge says it is not partial.
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["partial"] is False and j["missing"] == 0, j' "$dir/merged.json"
# One shard alone: exit 1 and no summary, naming how many are missing ...
set +e
"$bin" merge "$dir/s0.jsonl" --json > "$dir/half.json" 2> "$dir/half.err"
rc=$?
set -e
test "$rc" -eq 1
test ! -s "$dir/half.json"
grep -q "2 of the run's matches are missing (first: 2); --partial" "$dir/half.err"
# ... and with --partial exit 0, a summary marked partial listing the missing matches,
# those after the highest included.
"$bin" merge "$dir/s0.jsonl" --json --partial > "$dir/half.json" 2> "$dir/half.err"
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["missing_indices"] == [2, 3] and j["partial"] is True and j["missing"] == 2 and j["matches"] == 2, j' "$dir/half.json"
"$bin" merge "$dir/s0.jsonl" --partial > "$dir/half.txt" 2> /dev/null
grep -q "partial: 2 of the run's matches missing" "$dir/half.txt"
# Records of another run (a different latency) are refused, naming the difference.
py retime "$dir/s1.jsonl" latency_ms 70 > "$dir/other.jsonl"
set +e
"$bin" merge "$dir/s0.jsonl" "$dir/other.jsonl" 2> "$dir/err.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "other.jsonl:1: record of a different run" "$dir/err.txt"
grep -q "run.latency_ms: 35 vs 70" "$dir/err.txt"
# The records name their build: the commit of this checkout (built from one), else unknown.
root="$(cd "$here/../.." && pwd -P)"
want=unknown
if [ "$(git -C "$root" rev-parse --show-toplevel 2> /dev/null)" = "$root" ]; then
  want="$(git -C "$root" rev-parse HEAD)"
fi
python3 - "$dir/s0.jsonl" "$want" <<'PY'
import json, sys
r = json.loads(open(sys.argv[1]).readline())
b, c = r["run"]["build"], r["run"]["cpu"]
assert b["commit"] == sys.argv[2], "built at %s, the checkout is at %s: rebuild" % (b["commit"], sys.argv[2])
assert (b["dirty"] is None) == (b["commit"] == "unknown") and b["dirty"] in (None, True, False), b
assert "-ffp-contract=off" in b["flags"] and " -W" not in " " + b["flags"], b
assert b["compiler"] and set(b["libraries"]) == {"box2d", "opencv", "osmesa", "fuzzylite", "protobuf", "eigen"}, b
assert set(c["features"]) <= {"sse4.2", "avx", "avx2", "avx512f", "fma"} and c["arch"], c
PY
# Records of another build (one commit edited) are refused, naming the key ...
py setrun "$dir/s1.jsonl" build.commit '"0000000000000000000000000000000000000000"' > "$dir/built.jsonl"
set +e
"$bin" merge "$dir/s0.jsonl" "$dir/built.jsonl" 2> "$dir/err.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "built.jsonl:1: record of a different build than $dir/s0.jsonl:1 (run.build.commit: .* vs \"0000000000000000000000000000000000000000\"); --allow-mixed-builds" "$dir/err.txt"
# ... and taken with --allow-mixed-builds: the same figures, the summary saying so.
"$bin" merge "$dir/s0.jsonl" "$dir/built.jsonl" --allow-mixed-builds --json > "$dir/mixed.json"
python3 - "$dir/one.json" "$dir/mixed.json" <<'PY'
import json, sys
one, mixed = (json.load(open(p)) for p in sys.argv[1:3])
assert mixed.pop("mixed_builds") is True, mixed
builds = mixed.pop("builds")
assert len(builds) == 2 and builds[1]["commit"] == "0" * 40 and builds[0]["commit"] != "0" * 40, builds
assert mixed == one, (mixed, one)
assert "mixed_builds" not in one and "builds" not in one
PY
"$bin" merge "$dir/s0.jsonl" "$dir/built.jsonl" --allow-mixed-builds > "$dir/mixed.txt"
grep -q "Mixed builds (--allow-mixed-builds): the records are of 2 builds" "$dir/mixed.txt"
# Records written before records named their build: an unknown build, refused alike.
py setrun "$dir/s1.jsonl" build - > "$dir/old.jsonl"
set +e
"$bin" merge "$dir/s0.jsonl" "$dir/old.jsonl" 2> "$dir/err.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "old.jsonl:1: record of an unknown build (no run.build" "$dir/err.txt"
"$bin" merge "$dir/s0.jsonl" "$dir/old.jsonl" --allow-mixed-builds --json > "$dir/mixed.json"
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["mixed_builds"] is True and j["builds"][1] is None and len(j["builds"]) == 2, j' "$dir/mixed.json"
# Another CPU alone is no other build: shards of two machines merge as one run.
py setrun "$dir/s1.jsonl" cpu '{"arch": "x86_64", "model": "Other CPU", "features": {"sse4.2": true, "avx": false, "avx2": false, "avx512f": false, "fma": false}}' > "$dir/cpu.jsonl"
"$bin" merge "$dir/s0.jsonl" "$dir/cpu.jsonl" --json > "$dir/cpu.json"
diff "$dir/one.json" "$dir/cpu.json"
echo "shard merge ($mode): identical summaries and records"
