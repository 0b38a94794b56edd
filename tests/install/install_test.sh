#!/usr/bin/env bash
# The installed program (cmake --install), used the way a user would: from an empty
# working directory, with no SOCCERBENCH_* variable pointing anywhere. It must find
# its helpers in PREFIX/libexec/soccerbench/ and its data in PREFIX/share/soccerbench/
# and never reach into the source or build tree. The dynamic loader (LD_DEBUG=files)
# is the independent witness of which codec module and scene rasteriser ran; the
# scenario record's "file" says which scenario file was read.
# Usage: install_test.sh CMAKE BUILD_DIR SOURCE_DIR OSMESA(0|1)
set -euo pipefail
cmake="$1"
build="$(cd "$2" && pwd)"
src="$(cd "$3" && pwd)"
osmesa="$4"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
unset SOCCERBENCH_DATA_DIR SOCCERBENCH_CODEC_MODULE SOCCERBENCH_SCENE_HELPER
export SOCCERBENCH_CACHE_DIR=off  # the rasteriser must run, not a cached picture

"$cmake" --install "$build" --prefix "$tmp/p" >"$tmp/install.log"
p="$tmp/p"
share="$p/share/soccerbench"
helpers="$p/libexec/soccerbench"

# The layout: one program, its helpers, the data as in the source tree; no tests.
[ "$(ls "$p/bin")" = "soccerbench" ] || fail "bin/ holds $(ls "$p/bin" | tr '\n' ' ')"
want_helpers="soccerbench-codec.so"
[ "$osmesa" = 1 ] && want_helpers="soccerbench-codec.so soccerbench-scene"
[ "$(ls "$helpers" | tr '\n' ' ' | sed 's/ $//')" = "$want_helpers" ] ||
  fail "libexec/soccerbench/ holds $(ls "$helpers" | tr '\n' ' ')"
diff -r "$src/config" "$share/config" >/dev/null || fail "share/soccerbench/config differs from config/"
diff -r "$src/scenarios" "$share/scenarios" >/dev/null || fail "share/soccerbench/scenarios differs"
[ "$(ls "$p")" = "$(printf 'bin\nlibexec\nshare')" ] || fail "prefix holds $(ls "$p" | tr '\n' ' ')"
[ "$(ls "$p/share")" = "soccerbench" ] || fail "share/ holds $(ls "$p/share" | tr '\n' ' ')"

mkdir "$tmp/work"
cd "$tmp/work"
[ ! -e config ] && [ ! -e scenarios ] || fail "the working directory has data"
sb="$p/bin/soccerbench"

# Nothing the loader opened or started may be in the source or build tree (TMPDIR may
# be inside the build tree, so a path in the prefix is fine).
check_loads() {  # LOG WHAT
  local bad
  bad="$(grep -oE '(file=|transferring control: )/[^ ]+' "$1" | sed -E 's/^(file=|transferring control: )//' |
    grep -v -F "$p/" | grep -F -e "$src/" -e "$build/" || true)"
  [ -z "$bad" ] || fail "$2 reached into the source or build tree: $(echo "$bad" | head -3)"
}

# match in vision mode with a plot: the codec module and (with OSMesa) the rasteriser.
mode=vision
[ "$osmesa" = 1 ] || mode=truth
LD_DEBUG=files "$sb" match --mode "$mode" --duration 5 --plot x.png --json >m.json 2>ld.txt ||
  { tail -3 ld.txt; fail "match exited $?"; }
python3 - "$mode" <<'PY' || fail "match record"
import json, sys
r = json.load(open("m.json"))
assert r["run"]["mode"] == sys.argv[1], r["run"]["mode"]
assert r["frames"] > 100, r["frames"]
assert open("x.png", "rb").read(8) == b"\x89PNG\r\n\x1a\n", "x.png is not a PNG"
PY
grep -q "file=$helpers/soccerbench-codec.so .*dynamically loaded by " ld.txt ||
  fail "match did not load the installed codec module"
if [ "$osmesa" = 1 ]; then
  grep -q "transferring control: $helpers/soccerbench-scene\$" ld.txt ||
    fail "match did not run the installed scene rasteriser"
fi
check_loads ld.txt match

# A scenario by its installed name, and by its path in the data folder.
"$sb" scenario kickoff --json >s.json || fail "scenario kickoff exited $?"
"$sb" scenario scenarios/static_shot_left.yaml --seeds 2 --json >s2.json ||
  fail "scenario scenarios/static_shot_left.yaml exited $?"
python3 - "$share" <<'PY' || fail "scenario records"
import json, sys
share = sys.argv[1]
(k,) = json.load(open("s.json"))
assert k["scenario"] == "kickoff" and k["passed"], k
assert k["file"] == share + "/scenarios/kickoff.yaml", k["file"]
(s,) = json.load(open("s2.json"))
assert s["file"] == share + "/scenarios/static_shot_left.yaml", s["file"]
PY
# Neither a file nor an installed scenario: one clear line, exit 2.
set +e
"$sb" scenario no_such_scenario 2>err.txt >/dev/null
rc=$?
set -e
[ "$rc" = 2 ] || fail "scenario no_such_scenario exited $rc"
grep -q "no_such_scenario: no such file, nor scenarios/no_such_scenario.yaml in $share\$" err.txt ||
  fail "scenario no_such_scenario said: $(cat err.txt)"

# Config files named as in the README, from the data folder.
"$sb" match --mode truth --duration 2 --config config/examples/match.yaml \
  --pattern config/patterns/circles.yaml --json >c.json || fail "match --config config/... exited $?"

if [ "$osmesa" = 1 ]; then
  LD_DEBUG=files "$sb" render --out f.png >/dev/null 2>ld_render.txt || fail "render exited $?"
  [ "$(head -c 8 f.png | od -An -c | tr -d ' ')" = '211PNG\r\n032\n' ] || fail "f.png is not a PNG"
  grep -q "transferring control: $helpers/soccerbench-scene\$" ld_render.txt ||
    fail "render did not run the installed scene rasteriser"
  check_loads ld_render.txt render
fi

# SOCCERBENCH_DATA_DIR comes first.
mkdir -p "$tmp/mine/scenarios"
cp "$share/scenarios/kickoff.yaml" "$tmp/mine/scenarios/"
SOCCERBENCH_DATA_DIR="$tmp/mine" "$sb" scenario kickoff --list --json >l.json
grep -q "\"file\": \"$tmp/mine/scenarios/kickoff.yaml\"" l.json || fail "SOCCERBENCH_DATA_DIR: $(cat l.json)"

# The prefix can move as a whole: the lookups are relative to the executable.
mv "$p" "$tmp/q"
"$tmp/q/bin/soccerbench" scenario kickoff --list --json >q.json
grep -q "\"file\": \"$tmp/q/share/soccerbench/scenarios/kickoff.yaml\"" q.json ||
  fail "moved prefix: $(cat q.json)"
echo "install: prefix layout, match, scenario by name, render and lookups all from the prefix"
