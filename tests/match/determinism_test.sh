#!/usr/bin/env bash
# Determinism in one build, in the given mode:
# - match: same seed => the same record minus "timing" and the same per-frame
#   trajectory log byte for byte; a different seed => a different match;
# - bench: two runs, and --jobs 1 v --jobs 2, give the same records minus
#   "timing", match by match (and the matches differ among themselves).
# Usage: determinism_test.sh SOCCERBENCH MODE DURATION_S
set -euo pipefail
bin="$1"
mode="$2"
duration="$3"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
strip() {  # the record without timing (and, with "noseed", without the seed)
  python3 -c 'import json,sys
r = json.load(sys.stdin); r.pop("timing")
if len(sys.argv) > 1: r.pop("seed"); r["run"].pop("base_seed")
print(json.dumps(r, sort_keys=True))' "$@"
}
a="$("$bin" match --mode "$mode" --duration "$duration" --seed 42 --json --log "$dir/a.csv" | strip)"
b="$("$bin" match --mode "$mode" --duration "$duration" --seed 42 --json --log "$dir/b.csv" | strip)"
c="$("$bin" match --mode "$mode" --duration "$duration" --seed 42 --json | strip noseed)"
d="$("$bin" match --mode "$mode" --duration "$duration" --seed 43 --json | strip noseed)"
if [ "$a" != "$b" ]; then
  diff <(echo "$a") <(echo "$b") || true
  echo "FAIL: same seed, different record"
  exit 1
fi
if ! cmp -s "$dir/a.csv" "$dir/b.csv"; then
  diff "$dir/a.csv" "$dir/b.csv" | head -5 || true
  echo "FAIL: same seed, different trajectory log"
  exit 1
fi
if [ "$c" = "$d" ]; then
  echo "FAIL: different seeds gave identical matches"
  exit 1
fi
args=(bench --mode "$mode" --matches 4 --duration "$duration" --seed 7)
"$bin" "${args[@]}" --jobs 2 --out "$dir/j2a.jsonl" > /dev/null
"$bin" "${args[@]}" --jobs 2 --out "$dir/j2b.jsonl" > /dev/null
"$bin" "${args[@]}" --jobs 1 --out "$dir/j1.jsonl" > /dev/null
python3 - "$dir/j2a.jsonl" "$dir/j2b.jsonl" "$dir/j1.jsonl" <<'PY'
import json, sys
def records(path):  # index -> record minus timing
    out = {}
    for line in open(path):
        r = json.loads(line)
        r.pop("timing")
        out[r["index"]] = json.dumps(r, sort_keys=True)
    return out
a, b, one = (records(p) for p in sys.argv[1:])
assert sorted(a) == [0, 1, 2, 3], sorted(a)
for name, other in (("a second --jobs 2 run", b), ("--jobs 1", one)):
    for i in sorted(a):
        if a[i] != other.get(i):
            sys.exit("FAIL: bench match %d differs between --jobs 2 and %s" % (i, name))
# Matches of one bench have their own seeds: equal records would mean nothing was compared.
body = {i: json.loads(r) for i, r in a.items()}
for r in body.values():
    r.pop("seed"); r.pop("index"); r.pop("swapped"); r.pop("half_kickoffs")
if len({json.dumps(r, sort_keys=True) for r in body.values()}) < 2:
    sys.exit("FAIL: the bench's matches are all alike")
PY
echo "determinism ($mode): identical records and logs (match; bench runs and --jobs 1 v 2)"
