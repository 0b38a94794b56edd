#!/usr/bin/env bash
# bench options that do not apply are errors (exit 2, naming them), and
# --config honours the file's seed: like match --config.
set -euo pipefail
bin="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
refused() {  # refused "message" args...
  local msg="$1"
  shift
  set +e
  "$bin" bench "$@" > /dev/null 2> "$dir/err.txt"
  local rc=$?
  set -e
  if [ "$rc" -ne 2 ] || ! grep -q -- "$msg" "$dir/err.txt"; then
    echo "FAIL: bench $* -> exit $rc, stderr:"
    cat "$dir/err.txt"
    exit 1
  fi
}
refused "--shard applies to the goal-rate bench only" --drill shoot --shard 0/2
refused "--shard applies to the goal-rate bench only" --sweep latency=0,35 --shard 0/2
refused "--drill and --sweep: choose one" --drill shoot --sweep latency=0
refused "--trials and --time-limit apply to --drill only" --trials 5
refused "--trials and --time-limit apply to --drill only" --time-limit 3
refused "--plot applies to --sweep and --drill posture only" --plot x.png
refused "--plot applies to --sweep and --drill posture only" --drill shoot --plot x.png
refused "--matches does not apply to --drill" --drill shoot --matches 4
refused "--resume needs --out FILE" --resume
refused "--resume applies to the goal-rate bench only" --drill shoot --resume --out x.json
refused "'pid' is not fuzzy | proportional" --home pid
refused "--plant applies to --drill posture only" --drill shoot --plant kinematic
refused "--plant applies to --drill posture only" --plant kinematic
refused "'video' is not vision | truth" --mode video
# The config file's seed: is the base seed unless --seed is given.
printf 'duration_s: 3\nseed: 5\n' > "$dir/cfg.yaml"  # no mode: the bench's default, truth
"$bin" bench --config "$dir/cfg.yaml" --matches 2 --out "$dir/a.jsonl" --json > "$dir/a.json"
"$bin" bench --mode truth --duration 3 --seed 5 --matches 2 --json > "$dir/b.json"
"$bin" bench --mode truth --duration 3 --seed 6 --matches 2 --json > "$dir/c.json"
diff "$dir/a.json" "$dir/b.json"
! diff -q "$dir/a.json" "$dir/c.json" > /dev/null
grep -q '"base_seed":5' "$dir/a.jsonl"
grep -q '"config_hash":"0x' "$dir/a.jsonl"
# Controller files and rule bases reach the drills; bad ones are refused up front.
printf 'controller: proportional\ngains: {k_d: 0.425}\n' > "$dir/slow.yaml"
"$bin" bench --drill posture --plant kinematic --trials 10 --json > "$dir/p1.json"
"$bin" bench --drill posture --plant kinematic --trials 10 --away-config "$dir/slow.yaml" --json > "$dir/p2.json"
python3 - "$dir/p1.json" "$dir/p2.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for k in ("fuzzy", "proportional", "paired_difference_s"):
    assert k in a, k
assert a["plant"] == "kinematic"
# Half the distance gain: the proportional side is slower, the fuzzy side unchanged.
assert b["proportional"]["time_to_posture_s"]["p50"] > a["proportional"]["time_to_posture_s"]["p50"] + 0.5
assert b["fuzzy"] == a["fuzzy"]
PY
"$bin" bench --drill posture --plant kinematic --trials 10 --away-config "$dir/slow.yaml" \
  --plot "$dir/ecdf.png" --json > "$dir/p3.json"
test -s "$dir/ecdf.png"
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert "fuzzy-paper" in j and "proportional-tuned" in j' "$dir/p3.json"
refused "--home fuzzy contradicts" --home fuzzy --home-config "$dir/slow.yaml" --matches 2
printf 'controller: fuzzy\ngains: {k_d: -1}\n' > "$dir/bad.yaml"
refused "bad.yaml:2: gains:" --home-config "$dir/bad.yaml"
printf 'Engine: broken\n' > "$dir/broken.fll"
refused "broken.fll" --fll "$dir/broken.fll"
refused "--fll: no fuzzy side" --home proportional --fll "$dir/broken.fll"
# --rss-log: one line per match ended, counting 1..N, with this process's resident
# memory (the binary links OpenCV and Box2D: well over 10 MB, under 4 GB).
refused "--rss-log applies to the goal-rate bench only" --drill shoot --rss-log "$dir/rss.txt"
refused "same file as --out" --matches 2 --out "$dir/r.jsonl" --rss-log "$dir/r.jsonl"
"$bin" bench --matches 3 --duration 1 --jobs 2 --rss-log "$dir/rss.txt" > /dev/null
python3 - "$dir/rss.txt" <<'PY'
import sys
rows = [tuple(map(int, line.split())) for line in open(sys.argv[1])]
assert [r[0] for r in rows] == [1, 2, 3], rows
assert all(10_000 < r[1] < 4_000_000 for r in rows), rows
PY
echo "bench options: ok"
