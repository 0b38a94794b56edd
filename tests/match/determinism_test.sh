#!/usr/bin/env bash
# Same seed => the same record minus "timing", in the given mode; a different
# seed => a different match (compared without the seed itself).
set -euo pipefail
bin="$1"
mode="$2"
duration="$3"
strip() {  # the record without timing (and, with "noseed", without the seed)
  python3 -c 'import json,sys
r = json.load(sys.stdin); r.pop("timing")
if len(sys.argv) > 1: r.pop("seed"); r["run"].pop("base_seed")
print(json.dumps(r, sort_keys=True))' "$@"
}
a="$("$bin" match --mode "$mode" --duration "$duration" --seed 42 --json | strip)"
b="$("$bin" match --mode "$mode" --duration "$duration" --seed 42 --json | strip)"
c="$("$bin" match --mode "$mode" --duration "$duration" --seed 42 --json | strip noseed)"
d="$("$bin" match --mode "$mode" --duration "$duration" --seed 43 --json | strip noseed)"
if [ "$a" != "$b" ]; then
  diff <(echo "$a") <(echo "$b") || true
  echo "FAIL: same seed, different record"
  exit 1
fi
if [ "$c" = "$d" ]; then
  echo "FAIL: different seeds gave identical matches"
  exit 1
fi
echo "determinism ($mode): identical"
