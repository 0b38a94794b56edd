#!/usr/bin/env bash
# soccerbench bootstrap: installs what is missing (Debian packages), configures
# and builds incrementally, then runs the main job or the test suite.
#
#   tools/bootstrap.sh match [soccerbench match options]   default match, pictures in out/
#   tools/bootstrap.sh test                                  whole test suite (what CI runs;
#                                                            with CI=true also, under ASan +
#                                                            UBSan, the suite without the
#                                                            camera and the camera's tests,
#                                                            and 10 s of each fuzz target;
#                                                            SB_HARDEN=1: the whole suite
#                                                            under ASan instead of the
#                                                            camera's tests)
#   tools/bootstrap.sh build                                 install + build only
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
what="${1:-match}"
shift || true

packages=(
  build-essential cmake pkg-config git clang-format
  libbox2d-dev libeigen3-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libopencv-videoio-dev libopencv-calib3d-dev
  libosmesa6-dev libfuzzylite-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev parallel python3 libnlopt-cxx-dev
  libprotobuf-dev protobuf-compiler libasio-dev python3-protobuf
  clang libclang-rt-14-dev
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "bootstrap: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# CI builds treat warnings as errors; local builds only warn.
preset=release
[ "${CI:-}" = "true" ] && preset=ci
jobs="$(nproc 2>/dev/null || echo 2)"

# build [target]: configure once, then build incrementally (everything by default).
build() {
  install_missing
  if [ ! -f "build/$preset/CMakeCache.txt" ]; then
    cmake --preset "$preset" >&2
  fi
  cmake --build "build/$preset" -j"$jobs" ${1:+--target "$1"} >&2
}

# harden PRESET TARGETS [ctest args]: configure once, build TARGETS ("all", or a
# list), and run the suite (or the tests the ctest args pick) with every sanitizer
# report fatal; leaks inside third-party libraries are suppressed by name
# (tools/lsan.supp).
harden() {
  local p="$1" targets="$2"
  shift 2
  [ -f "build/$p/CMakeCache.txt" ] || cmake --preset "$p" >&2
  if [ "$targets" = all ]; then
    cmake --build "build/$p" -j"$jobs" >&2
  else
    # shellcheck disable=SC2086 # a list of target names
    cmake --build "build/$p" -j"$jobs" --target $targets >&2
  fi
  mkdir -p "build/$p/tmp"
  TMPDIR="$root/build/$p/tmp" SOCCERBENCH_CACHE_DIR="$root/build/$p/cache" ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 \
    LSAN_OPTIONS=suppressions="$root/tools/lsan.supp" \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "build/$p" -j"$jobs" --output-on-failure --timeout 1800 "$@"
}

case "$what" in
  build)
    build
    ;;
  match)
    build soccerbench
    mkdir -p out
    # The whole match is played and plotted; the video keeps the 20 s around its first
    # two goals (the match is replayed up to them; no goal: the first 20 s).
    # JSON to a temporary first, so a failed run leaves no half-written summary.
    if "build/$preset/tools/soccerbench" match --home fuzzy --away proportional --mode vision \
      --plot out/orbit.png --record out/match.avi --record-range goals --json "$@" \
      > out/.match.json.tmp; then
      mv out/.match.json.tmp out/match.json
      cat out/match.json
    else
      rc=$?
      rm -f out/.match.json.tmp
      exit "$rc"
    fi
    echo "bootstrap: wrote out/match.json, out/orbit.png, out/match.avi" >&2
    ;;
  test)
    build
    # Each build tree's tests keep their files in its own tmp/ (and the scene cache in
    # its own cache/, not in $HOME), so two suites
    # running at once (two presets, two checkouts) never share a scratch folder.
    mkdir -p "build/$preset/tmp"
    TMPDIR="$root/build/$preset/tmp" SOCCERBENCH_CACHE_DIR="$root/build/$preset/cache" \
      ctest --test-dir "build/$preset" -j"$jobs" --output-on-failure --timeout 600 "$@"
    # CI also runs, under ASan + UBSan (any report fails its test, no recovery):
    # - the whole suite without the camera (the nogl-asan preset: truth mode, every
    #   loader, the CLI, bench, net);
    # - the camera's and the vision's tests on rendered frames (label "camera" of
    #   the asan preset: renderer, body cast, scene child, vision against the
    #   renderer's truth), built alone;
    # then fuzzes every input reader for a bounded time with libFuzzer (clang).
    if [ "${CI:-}" = "true" ] || [ "${SB_HARDEN:-}" = "1" ]; then
      harden nogl-asan all "$@"
      if [ "${SB_HARDEN:-}" != "1" ]; then
        harden asan "camera_test vision_render_test" -L camera "$@"
      fi
      [ -f build/fuzz/CMakeCache.txt ] || cmake --preset fuzz >&2
      cmake --build build/fuzz -j"$jobs" --target fuzz_all >&2
      tools/fuzz.sh build/fuzz "${SB_FUZZ_SECONDS:-10}"
    fi
    # SB_HARDEN=1 runs the whole suite, camera included, under ASan + UBSan.
    if [ "${SB_HARDEN:-}" = "1" ]; then
      harden asan all "$@"
    fi
    ;;
  *)
    echo "usage: tools/bootstrap.sh match|test|build [options]" >&2
    exit 2
    ;;
esac
