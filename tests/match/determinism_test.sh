#!/usr/bin/env bash
# Same seed => the same JSON (minus the wall-clock fields), in the given mode;
# a different seed => a different match.
set -euo pipefail
bin="$1"
mode="$2"
duration="$3"
strip() { grep -v -E '"(wall_s|realtime_factor|vision_ms_mean)"'; }
a="$("$bin" match --mode "$mode" --duration "$duration" --seed 42 --json | strip)"
b="$("$bin" match --mode "$mode" --duration "$duration" --seed 42 --json | strip)"
c="$("$bin" match --mode "$mode" --duration "$duration" --seed 43 --json | strip)"
if [ "$a" != "$b" ]; then
  diff <(echo "$a") <(echo "$b") || true
  echo "FAIL: same seed, different JSON"
  exit 1
fi
if [ "$a" = "$c" ]; then
  echo "FAIL: different seeds gave identical matches"
  exit 1
fi
echo "determinism ($mode): identical"
