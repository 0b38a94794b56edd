#!/usr/bin/env bash
# CLI behaviour: outputs are written, bad input gives exit 2 with a message
# naming the file / key, and a failing scenario gives a non-zero exit.
set -euo pipefail
bin="$1"
src="$2"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
"$bin" match --mode truth --duration 4 --seed 3 --plot "$dir/orbit.png" --log "$dir/traj.csv" \
  --record "$dir/m.avi" > "$dir/summary.txt"
test -s "$dir/orbit.png"
test -s "$dir/m.avi"
test "$(wc -l < "$dir/traj.csv")" -gt 100
grep -q "home (yellow, fuzzy)" "$dir/summary.txt"
# A config file sets the options; explicit flags win.
printf 'mode: truth\nduration_s: 2\ncontrollers: {yellow: proportional}\n' > "$dir/cfg.yaml"
"$bin" match --config "$dir/cfg.yaml" --json > "$dir/cfg.json"
grep -q '"controller": "proportional"' "$dir/cfg.json"
grep -q '"duration_s": 2.0' "$dir/cfg.json"
# Unknown key -> exit 2, message names file:line: key.
printf 'mode: truth\nspeed: 3\n' > "$dir/bad.yaml"
set +e
"$bin" scenario "$dir/bad.yaml" 2> "$dir/err.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "bad.yaml:2: speed: unknown key" "$dir/err.txt"
# A scenario whose expectation cannot hold -> exit 1.
printf 'duration_s: 0.5\nreferee: {enabled: false}\nrobots:\n  - {robot: yellow1, pose: [0, 0, 0]}\nexpect:\n  goal_within_s: 0.4\n' > "$dir/fail.yaml"
set +e
"$bin" scenario "$dir/fail.yaml" > "$dir/fail.txt"
rc=$?
set -e
test "$rc" -eq 1
grep -q "^FAIL" "$dir/fail.txt"
# --json on scenarios is an array with one object per file.
"$bin" scenario "$src/scenarios/turn_in_place.yaml" --json > "$dir/s.json"
grep -q '"passed": true' "$dir/s.json"
# .mp4 either works or fails with a clear message (exit 2).
set +e
"$bin" match --mode truth --duration 0.5 --record "$dir/m.mp4" > /dev/null 2> "$dir/mp4.txt"
rc=$?
set -e
if [ "$rc" -ne 0 ]; then
  test "$rc" -eq 2
  grep -q "m.mp4" "$dir/mp4.txt"
fi
# Overlapping shards are refused.
"$bin" bench --matches 2 --duration 1 --mode truth --out "$dir/a.jsonl" > /dev/null
set +e
"$bin" merge "$dir/a.jsonl" "$dir/a.jsonl" 2> "$dir/merge.txt"
rc=$?
set -e
test "$rc" -eq 2
grep -q "appears twice" "$dir/merge.txt"
# Sweep: a table and a plot; drill: Wilson intervals per controller.
"$bin" bench --sweep latency=0,70 --matches 2 --duration 3 --mode truth --plot "$dir/sweep.png" \
  > "$dir/sweep.txt"
test -s "$dir/sweep.png"
test "$(grep -c -E '^ +(0|70) ' "$dir/sweep.txt")" -eq 2
"$bin" bench --drill shoot --trials 4 --time-limit 3 --json > "$dir/drill.json"
grep -q '"wilson95"' "$dir/drill.json"
grep -q '"proportional"' "$dir/drill.json"

# Collinear calibration points: refused with exit 2 for every model.
printf 'points:\n' > "$dir/line.yaml"
for k in 0 1 2 3 4 5 6 7; do echo "  - {u: $((50 + 60 * k)), v: $((40 + 45 * k)), x: 0.$k, y: 0.$k}" >> "$dir/line.yaml"; done
for m in bilinear homography camera; do
  set +e
  "$bin" calibrate --points "$dir/line.yaml" --model "$m" --out "$dir/c.yaml" 2> "$dir/cal.txt"
  rc=$?
  set -e
  test "$rc" -eq 2
  grep -q "collinear" "$dir/cal.txt"
  test ! -e "$dir/c.yaml"
done
echo "cli: calibration refusals ok"
echo "cli: ok"
