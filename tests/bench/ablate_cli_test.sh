#!/usr/bin/env bash
# `ablate` from the command line: two shards merged with `merge --design` give the
# report of one run; --resume plays nothing more; a forest plot is written; a half-merged
# design exits 1 and counts what is missing (--partial: a report marked partial); cells of
# another build are refused unless --allow-mixed-builds; a bad design exits 2 with file:line and
# leaves no output. Usage: ablate_cli_test.sh SOCCERBENCH
set -euo pipefail
bin="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
cat > "$dir/d.yaml" <<'YAML'
matches: 4
duration_s: 3
seed: 5
factors:
  motion: [proportional, fuzzy]
  latency_ms: [35, 70]
YAML
"$bin" ablate "$dir/d.yaml" --jobs 2 --json --out "$dir/one" --plot "$dir/forest.png" > "$dir/one.json"
test -s "$dir/forest.png"
test "$(ls "$dir/one" | grep -c '^cell-0[0-3].jsonl$')" -eq 4
"$bin" ablate "$dir/d.yaml" --shard 0/2 --out "$dir/sh" > /dev/null
"$bin" ablate "$dir/d.yaml" --shard 1/2 --out "$dir/sh" > /dev/null
"$bin" merge --design "$dir/d.yaml" "$dir/sh" --json > "$dir/merged.json"
python3 - "$dir/one.json" "$dir/merged.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for c in b["cells"]:
    assert c.pop("missing") == 0, c
assert a["cells"] == b["cells"], "cells differ"
assert a["effects"] == b["effects"] and a["interactions"] == b["interactions"], "effects differ"
assert len(a["cells"]) == 4 and len(a["effects"]) == 2 and len(a["interactions"]) == 1
# 4 matches a cell: every interval is left out, "n too small".
for e in a["effects"] + a["interactions"]:
    assert e["ci95"] is None and e["ci_note"] == "n too small", e
for c in a["cells"]:
    for k in ("goals_for", "goals_against", "difference"):
        assert c[k]["ci95"] is None and c[k]["ci_note"] == "n too small" and c[k]["n"] == 4, c
assert b["partial"] is False and b["missing"] == 0, b
PY
"$bin" ablate "$dir/d.yaml" --out "$dir/one" --resume > "$dir/one.txt"
grep -q "goals/match for .* (n too small)" "$dir/one.txt"
grep -q "^  motion fuzzy vs proportional: [-+][0-9.]* goals/match (n too small)$" "$dir/one.txt"
# Resuming a finished run plays nothing and reports the same.
"$bin" ablate "$dir/d.yaml" --json --out "$dir/one" --resume > "$dir/again.json"
cmp "$dir/one.json" "$dir/again.json"
# Half of the shards: exit 1 and no report, the missing matches counted ...
set +e
"$bin" merge --design "$dir/d.yaml" "$dir"/sh/cell-0*.shard-0of2.jsonl --json --plot "$dir/half.png" > "$dir/half.json" 2> "$dir/half.err"
rc=$?
set -e
test "$rc" -eq 1
test ! -s "$dir/half.json"
test ! -e "$dir/half.png"
grep -q "8 matches of the design are missing; --partial" "$dir/half.err"
# ... with --partial, exit 0 and a report marked partial.
"$bin" merge --design "$dir/d.yaml" "$dir"/sh/cell-0*.shard-0of2.jsonl --json --partial > "$dir/half.json" 2> /dev/null
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["partial"] is True and j["missing"] == 8 and all(c["missing"] == 2 for c in j["cells"]), j' "$dir/half.json"
"$bin" merge --design "$dir/d.yaml" "$dir"/sh/cell-0*.shard-0of2.jsonl --partial > "$dir/half.txt" 2> /dev/null
grep -q "^partial: 8 matches of the design are missing" "$dir/half.txt"
# Cells of another build (one file's commit edited): merge --design and ablate --resume
# refuse them, naming the file; --allow-mixed-builds takes them and the report says so.
here="$(cd "$(dirname "$0")" && pwd)"
zeros='"0000000000000000000000000000000000000000"'
f="$dir/sh/cell-01.shard-1of2.jsonl"
python3 "$here/jsonl.py" setrun "$f" build.commit "$zeros" > "$dir/edited" && mv "$dir/edited" "$f"
set +e
"$bin" merge --design "$dir/d.yaml" "$dir/sh" 2> "$dir/mixed.err"
rc=$?
set -e
test "$rc" -eq 2
grep -q "cell-01.shard-1of2.jsonl:1: record of a different build than .*cell-00.shard-0of2.jsonl:1 (run.build.commit: " "$dir/mixed.err"
"$bin" merge --design "$dir/d.yaml" "$dir/sh" --allow-mixed-builds --json > "$dir/mixed.json"
python3 - "$dir/merged.json" "$dir/mixed.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert b.pop("mixed_builds") is True and [x["commit"] for x in b.pop("builds")][1] == "0" * 40, b
assert a == b, "the figures differ"
PY
"$bin" merge --design "$dir/d.yaml" "$dir/sh" --allow-mixed-builds | grep -q "Mixed builds (--allow-mixed-builds): the records are of 2 builds"
f="$dir/one/cell-02.jsonl"
python3 "$here/jsonl.py" setrun "$f" build.commit "$zeros" > "$dir/edited" && mv "$dir/edited" "$f"
set +e
"$bin" ablate "$dir/d.yaml" --out "$dir/one" --resume 2> "$dir/mixed.err" > /dev/null
rc=$?
set -e
test "$rc" -eq 2
grep -q "cell-02.jsonl:1: record of a different build than this build" "$dir/mixed.err"
"$bin" ablate "$dir/d.yaml" --out "$dir/one" --resume --allow-mixed-builds --json > "$dir/mixed.json" 2> /dev/null
python3 - "$dir/one.json" "$dir/mixed.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert b.pop("mixed_builds") is True and len(b.pop("builds")) == 2, b
assert a == b, "the figures differ"
PY
# A bad design: exit 2, file:line:key, no output folder.
printf 'factors:\n  motion: [fuzzy, proportional]\n  fuzzy_backward: [true, false]\n' > "$dir/bad.yaml"
set +e
"$bin" ablate "$dir/bad.yaml" --out "$dir/bad_out" 2> "$dir/bad.err"
rc=$?
set -e
test "$rc" -eq 2
grep -q "bad.yaml:3: factors.fuzzy_backward: does not apply" "$dir/bad.err"
test ! -e "$dir/bad_out"
echo "ablate cli: ok"
