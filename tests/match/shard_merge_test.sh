#!/usr/bin/env bash
# A benchmark split into 2 shards and merged gives exactly the summary of one run.
set -euo pipefail
bin="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
args=(--matches 4 --duration 6 --mode truth --seed 5)
"$bin" bench "${args[@]}" --json --out "$dir/all.jsonl" > "$dir/one.json"
"$bin" bench "${args[@]}" --shard 0/2 --out "$dir/s0.jsonl" > /dev/null
"$bin" bench "${args[@]}" --shard 1/2 --out "$dir/s1.jsonl" > /dev/null
"$bin" merge "$dir/s1.jsonl" "$dir/s0.jsonl" --json > "$dir/merged.json"
diff "$dir/one.json" "$dir/merged.json"
# Two jobs give the same records as one (timing fields aside).
"$bin" bench "${args[@]}" --jobs 2 --json --out "$dir/j2.jsonl" > "$dir/two.json"
diff "$dir/one.json" "$dir/two.json"
strip() { sed -E 's/,"wall_s":[^,}]*//; s/,"realtime_factor":[^,}]*//; s/,"vision_ms_mean":[^,}]*//' "$1"; }
diff <(strip "$dir/all.jsonl") <(strip "$dir/j2.jsonl")
test "$(wc -l < "$dir/all.jsonl")" -eq 4
test "$(wc -l < "$dir/s0.jsonl")" -eq 2
echo "shard merge: identical summaries"
