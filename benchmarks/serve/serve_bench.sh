#!/usr/bin/env bash
# serve's speed with external teams: N instances side by side, each a
# `serve --sync --speed max` with our fuzzy client as the external yellow team
# (answering at once) against the built-in proportional blue one.
# Prints one JSON line per instance: real-time factor, send latency, peak RSS
# of the server and of the client; progress on stderr when it is a terminal.
#
#   benchmarks/serve/serve_bench.sh SOCCERBENCH [instances=1] [feed=truth] [duration_s=60]
set -euo pipefail
bin="$1"
n="${2:-1}"
feed="${3:-truth}"
duration="${4:-60}"
dir="$(mktemp -d)"
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$dir"' EXIT
for i in $(seq 0 $((n - 1))); do
  off=$((500 + 20 * i))
  /usr/bin/time -f '%M' -o "$dir/client$i.rss" "$bin" client --team yellow --controller fuzzy \
    --port-offset "$off" > /dev/null 2> "$dir/client$i.err" &
  /usr/bin/time -f '%M' -o "$dir/serve$i.rss" "$bin" serve --yellow external --blue proportional \
    --sync --speed max --feed "$feed" --duration "$duration" --port-offset "$off" --json \
    > "$dir/serve$i.json" 2> "$dir/serve$i.err" &
done
[ -t 2 ] && echo "serve_bench: $n instance(s), $feed feed, $duration s each ..." >&2
wait
for i in $(seq 0 $((n - 1))); do
  python3 - "$dir/serve$i.json" "$dir/serve$i.rss" "$dir/client$i.rss" "$i" "$n" "$feed" <<'PY'
import json, sys
rec = json.load(open(sys.argv[1]))
rss = lambda p: int(open(p).read().split()[-1]) / 1024.0
t = rec["timing"]
print(json.dumps({"instance": int(sys.argv[4]), "instances": int(sys.argv[5]), "feed": sys.argv[6],
                  "duration_s": rec["duration_s"] if "duration_s" in rec else rec["run"]["duration_s"],
                  "realtime_factor": t["realtime_factor"],
                  "send_latency_ms_p50": t["send_latency_ms_p50"],
                  "send_latency_ms_p99": t["send_latency_ms_p99"],
                  "late": rec["external"]["yellow"]["late"],
                  "server_peak_mb": round(rss(sys.argv[2]), 1),
                  "client_peak_mb": round(rss(sys.argv[3]), 1)}))
PY
done
