#!/usr/bin/env bash
# Robustness curves (issue 13): goal rate of both controllers (home fuzzy, away
# proportional, sides swapped every other match) and the vision's ball error against
# the frame-drop rate, the camera bump (not recalibrated) and the light level after a
# step, in vision mode. Plots by the project's own plotting (bench --sweep --plot,
# --vision-plot), the table as CSV and markdown (tools/robustness_table.py).
#   tools/robustness_curves.sh BINARY OUTDIR [MATCHES] [DURATION_S] [JOBS]
set -euo pipefail
bin=${1:?soccerbench binary}
out=${2:?output folder}
matches=${3:-10}
duration=${4:-60}
jobs=${5:-2}
mkdir -p "$out"
run() {  # name sweep
  nice -n 10 "$bin" bench --mode vision --matches "$matches" --duration "$duration" \
    --jobs "$jobs" --seed 1 --sweep "$2" --out "$out/robustness_$1.json" \
    --plot "$out/robustness_$1_goals.png" --vision-plot "$out/robustness_$1_vision.png" >/dev/null
  echo "$1 done" >&2
}
run drop drop=0,0.3,0.6,0.8,0.9
run bump bump=0,8,16,32,64
run light light=1,0.5,0.25,0.15,0.1
python3 "$(dirname "$0")/robustness_table.py" "$out"/robustness_{drop,bump,light}.json \
  --csv "$out/robustness.csv"
