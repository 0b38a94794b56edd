#!/usr/bin/env bash
# serve against client: our fuzzy team through the network (client) plays the
# built-in proportional one (serve). Under --sync --speed max the same seed
# gives the same record; two matches appended with --out merge into a summary.
# usage: serve_client_test.sh SOCCERBENCH [vision]
set -euo pipefail
bin="$1"
feed="${2:-truth}"
dir="$(mktemp -d)"
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$dir"' EXIT

# A port offset no other net test holds: an flock on the same files as
# port_offset.h / port_offset.py, held on fd 9 until the script ends (the matches
# below run one after another, so they share it). Multicast receivers share ports,
# so only the lock proves the offset is ours.
off=""
for o in $(seq 2000 10 8990); do
  { exec 9<> "/tmp/soccerbench-net-offset-$o.lock"; } 2> /dev/null || continue
  chmod 666 "/tmp/soccerbench-net-offset-$o.lock" 2> /dev/null || true
  if flock -n 9 && python3 -c 'import socket,sys; socket.socket(socket.AF_INET, socket.SOCK_DGRAM).bind(("127.0.0.1", int(sys.argv[1])))' $((20011 + o)) 2> /dev/null; then
    off=$o
    break
  fi
  exec 9>&-
done
[ -n "$off" ] || { echo "FAIL: no free port offset in 2000..8990"; exit 1; }

play() {  # play OUT OFFSET [serve options...]
  local out="$1" off="$2"
  shift 2
  "$bin" client --team yellow --controller fuzzy --port-offset "$off" --json \
    > "$out.client" 2> "$out.client.err" &
  local client=$!
  "$bin" serve --yellow external --blue proportional --sync --speed max \
    --port-offset "$off" --json "$@" > "$out"
  wait "$client"
}
strip() {  # the record without wall-clock figures
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d.pop("timing"); print(json.dumps(d, sort_keys=True))' "$1"
}

# Usage errors: exit 2, naming the option.
refused() {  # refused "message" args...
  local msg="$1"
  shift
  set +e
  "$bin" "$@" > /dev/null 2> "$dir/err.txt"
  local rc=$?
  set -e
  if [ "$rc" -ne 2 ] || ! grep -q -- "$msg" "$dir/err.txt"; then
    echo "FAIL: $* -> exit $rc, stderr:"
    cat "$dir/err.txt"
    exit 1
  fi
}
sc="$(dirname "$0")/../../scenarios/static_shot_right.yaml"
refused "'robot' is not external" serve --yellow robot
refused "--speed: 'fast' is not realtime" serve --speed fast
refused "--sync: no side is external" serve --yellow fuzzy --blue proportional --sync
refused "--matches does not apply to --scenario" serve --scenario "$sc" --matches 3
refused "--out does not apply to --scenario" serve --scenario "$sc" --out x.jsonl
refused "vision address" serve --vision-addr nowhere
refused "--defends: 'middle' is not left | right" client --defends middle

play "$dir/a.json" "$off" --duration 30 --seed 5
play "$dir/b.json" "$off" --duration 30 --seed 5
if [ "$(strip "$dir/a.json")" != "$(strip "$dir/b.json")" ]; then
  echo "FAIL: same seed, different records"
  diff <(strip "$dir/a.json" | tr ',' '\n') <(strip "$dir/b.json" | tr ',' '\n') | head -20
  exit 1
fi
python3 - "$dir/a.json" "$dir/a.json.client" <<'PY'
import json, sys
rec, cl = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
ext = rec["external"]["yellow"]
assert rec["home"]["controller"] == "external", rec["home"]
assert ext["late"] == 0 and ext["dropped"] == 0, ext
assert ext["packets"] == rec["external"]["frames_sent"], (ext, rec["external"])
assert cl["halted"] and cl["frames"] == ext["packets"], (cl, ext)
# Goals in the client's last frame are the record's.
assert cl["score"] == {"yellow": rec["home"]["goals"], "blue": rec["away"]["goals"]}, (cl, rec)
# The fuzzy team through the network plays football: it touches the ball.
assert rec["home"]["shots"] > 0, rec["home"]
print("serve v client:", rec["home"]["goals"], ":", rec["away"]["goals"], ext)
PY

# A different seed is a different match (the seed reaches the built-in side).
play "$dir/c.json" "$off" --duration 30 --seed 6
if [ "$(strip "$dir/a.json")" = "$(strip "$dir/c.json")" ]; then
  echo "FAIL: seeds 5 and 6 gave the same record"
  exit 1
fi

# Two matches in a row, appended for merge; one client plays both.
"$bin" client --team yellow --controller fuzzy --port-offset "$off" --keep-going \
  --idle-timeout-ms 2000 --json > "$dir/k.client" &
client=$!
"$bin" serve --yellow external --blue proportional --sync --speed max --port-offset "$off" \
  --duration 10 --matches 2 --out "$dir/runs.jsonl" > /dev/null
wait "$client"
[ "$(wc -l < "$dir/runs.jsonl")" -eq 2 ] || { echo "FAIL: --out holds $(wc -l < "$dir/runs.jsonl") records"; exit 1; }
"$bin" merge "$dir/runs.jsonl" --json > "$dir/summary.json"
python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); assert s["matches"] == 2 and s["home"]["controller"] == "external", s' "$dir/summary.json"
python3 -c 'import json,sys; c=json.load(open(sys.argv[1])); assert c["matches"] == 2, c' "$dir/k.client"

# A team's CI: our scenario library against the team's software (here: client).
"$bin" client --team yellow --controller fuzzy --port-offset "$off" > /dev/null &
"$bin" serve --scenario "$(dirname "$0")/../../scenarios/static_shot_right.yaml" \
  --yellow external --blue proportional --sync --speed max --port-offset "$off" > "$dir/sc.txt" \
  || { echo "FAIL: scenario through serve"; cat "$dir/sc.txt"; exit 1; }
wait
grep -q "^PASS  static_shot_right" "$dir/sc.txt"

if [ "$feed" = "vision" ]; then
  # Vision feed: the frames are our camera -> vision -> filters, not the truth.
  play "$dir/v.json" "$off" --duration 5 --seed 5 --feed vision
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); v=d["vision"]; assert d["run"]["mode"] == "vision" and v["ball_rmse_mm"] > 0 and d["external"]["yellow"]["late"] == 0, d' "$dir/v.json"
fi
echo ok
