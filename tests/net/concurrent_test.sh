#!/usr/bin/env bash
# Two net suites at once (two checkouts' ctest, or ctest -j) must not cross-talk:
# the net tests run as two streams side by side, each test against its twin, and
# both streams pass. Each test holds a lock on its port offset (port_offset.*), so
# twins never share one; with fixed offsets the twins bind the same command port
# and hear each other's multicast frames.
# usage: concurrent_test.sh SOCCERBENCH SERVER_TEST FEED [SYSTEM_PYTHON PY_PROTO_DIR]
set -euo pipefail
bin="$1"
server_test="$2"
feed="$3"
sys_python="${4:-}"
py_out="${5:-}"
here="$(cd "$(dirname "$0")" && pwd)"
dir="$(mktemp -d)"
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$dir"' EXIT

stream() {  # stream NAME: the net tests one after another, a log each
  local name="$1" rc=0
  "$server_test" > "$dir/$name.server.log" 2>&1 || { echo "$name: net_server_test failed"; rc=1; }
  if [ -n "$sys_python" ]; then
    "$sys_python" "$here/python_client_test.py" "$bin" "$py_out" > "$dir/$name.python.log" 2>&1 ||
      { echo "$name: python_client_test failed"; rc=1; }
  fi
  "$here/serve_client_test.sh" "$bin" "$feed" > "$dir/$name.serve.log" 2>&1 ||
    { echo "$name: serve_client_test failed"; rc=1; }
  python3 "$here/serve_first_contact_test.py" "$bin" "$feed" > "$dir/$name.first.log" 2>&1 ||
    { echo "$name: serve_first_contact_test failed"; rc=1; }
  return "$rc"
}

t0=$(date +%s)
stream a &
a=$!
stream b &
b=$!
rc=0
wait "$a" || rc=1
wait "$b" || rc=1
if [ "$rc" -ne 0 ]; then
  for f in "$dir"/*.log; do
    echo "=== $(basename "$f")"
    tail -n 25 "$f"
  done
  exit 1
fi
echo "ok: two net suites side by side in $(($(date +%s) - t0)) s"
