#!/usr/bin/env python3
"""serve on first contact, without any team software: it says where it waits,
gives up with a clear message when lockstep has nobody to wait for, names an
external side "external", and on Ctrl-C writes a record marked partial and exits
130. On a port offset no other net test holds while it runs (port_offset.py).

usage: serve_first_contact_test.py SOCCERBENCH [vision]
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import port_offset  # noqa: E402

BIN = sys.argv[1]
FEED = sys.argv[2] if len(sys.argv) > 2 else "truth"
# One offset for the cases, which run one after another; ours while this runs.
OFFSET, _LOCK = port_offset.claim()


def fail(msg, *details):
    print("FAIL:", msg)
    for d in details:
        print(d)
    sys.exit(1)


def waiting_line(offset):
    return ("serve: waiting for yellow commands on 127.0.0.1:%d (port offset %d); vision on "
            "224.0.0.1:%d" % (20011 + offset, offset, 10002 + offset))


def read_until(stream, text, timeout_s):
    """Lines of `stream` up to the one containing `text`, and when that came."""
    lines, t0 = [], time.monotonic()
    while time.monotonic() - t0 < timeout_s:
        line = stream.readline()
        if not line:
            break
        lines.append(line)
        if text in line:
            return lines, time.monotonic()
    fail("no line with %r within %g s" % (text, timeout_s), "".join(lines))


def lockstep_with_nobody(tmp):
    """--sync, no team: the waiting line at once, then exit 1 after --wait-s naming the port."""
    off = OFFSET
    out = os.path.join(tmp, "none.jsonl")
    t0 = time.monotonic()
    p = subprocess.Popen([BIN, "serve", "--yellow", "external", "--sync", "--speed", "max",
                          "--duration", "5", "--wait-s", "1", "--port-offset", str(off), "--json",
                          "--out", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _, seen = read_until(p.stderr, waiting_line(off), 10)
    try:
        stdout, rest = p.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        p.kill()
        fail("serve --sync --wait-s 1 with no team still runs after 20 s")
    took = time.monotonic() - t0
    if seen - t0 > 0.9:
        fail("the waiting line came %.2f s after the start, not when waiting began" % (seen - t0))
    if p.returncode != 1:
        fail("exit %d, expected 1" % p.returncode, rest)
    msg = "serve: no yellow commands on 127.0.0.1:%d within 1 s (--wait-s)" % (20011 + off)
    if msg not in rest:
        fail("no %r on stderr" % msg, rest)
    if not 1.0 <= took < 8.0:
        fail("gave up after %.2f s, expected just over --wait-s 1" % took)
    if stdout.strip():
        fail("a record on stdout although nothing was played", stdout)
    if os.path.exists(out) and os.path.getsize(out) > 0:
        fail("a record in --out although nothing was played")


def ctrl_c_mid_match(tmp):
    """Paced, no team: Ctrl-C after ~1.5 s -> exit 130, a partial record in --json and --out."""
    off = OFFSET
    out = os.path.join(tmp, "runs.jsonl")
    p = subprocess.Popen([BIN, "serve", "--yellow", "external", "--blue", "proportional",
                          "--speed", "realtime", "--duration", "120", "--port-offset", str(off),
                          "--json", "--out", out],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    read_until(p.stderr, waiting_line(off), 10)
    time.sleep(1.5)
    p.send_signal(signal.SIGINT)
    try:
        stdout, rest = p.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        p.kill()
        fail("serve still runs 10 s after SIGINT")
    if p.returncode != 130:
        fail("exit %d after SIGINT, expected 130" % p.returncode, rest)
    rec = json.loads(stdout)
    lines = open(out).read().splitlines()
    if len(lines) != 1:
        fail("--out holds %d lines, expected 1" % len(lines))
    for r in (rec, json.loads(lines[0])):
        if r.get("partial") is not True:
            fail("record without \"partial\": true", json.dumps(r)[:400])
        # Real time: 1.5 s of wall is about 1.5 s of play (less the kickoff stoppage).
        if not 0.3 <= r["played_s"] <= 10.0:
            fail("played_s %s after 1.5 s of real time" % r["played_s"])
        if r["frames"] <= 0 or r["external"]["frames_sent"] <= 0:
            fail("no frames in the partial record", json.dumps(r)[:400])
    if "serve: interrupted at" not in rest:
        fail("no end line saying 'interrupted'", rest)
    # merge does not count a cut-short match as one.
    m = subprocess.run([BIN, "merge", out], capture_output=True, text=True, timeout=30)
    if m.returncode != 2 or "runs.jsonl:1: a partial record" not in m.stderr:
        fail("merge of a partial record: exit %d" % m.returncode, m.stderr)


def text_summary_names_external(tmp):
    """The human summary calls the external side "external", with the end line on stderr."""
    off = OFFSET
    p = subprocess.run([BIN, "serve", "--yellow", "external", "--blue", "fuzzy", "--speed", "max",
                        "--duration", "1", "--port-offset", str(off)],
                       capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        fail("exit %d" % p.returncode, p.stderr)
    if "home (yellow, external)" not in p.stdout or "away (blue, fuzzy)" not in p.stdout:
        fail("the summary does not name the sides", p.stdout)
    if waiting_line(off) not in p.stderr:
        fail("no waiting line", p.stderr)
    end = [l for l in p.stderr.splitlines() if l.startswith("serve: ended at 1.0 s: 0 : 0")]
    if not end or "(yellow external, blue fuzzy)" not in end[0] or \
            "yellow 0 commands in 0 packets" not in end[0]:
        fail("no end line with score, sides and commands", p.stderr)


def implausible_vision_feed(tmp):
    """--feed vision through a tilted camera: the warning, the record's "warnings", --strict 3."""
    off = OFFSET
    cfg = os.path.join(tmp, "tilt.yaml")
    with open(cfg, "w") as f:
        f.write("camera: {tilt_deg: 10}\n")
    p = subprocess.run([BIN, "serve", "--feed", "vision", "--config", cfg, "--speed", "max",
                        "--duration", "15", "--port-offset", str(off), "--json", "--strict"],
                       capture_output=True, text=True, timeout=120)
    if p.returncode != 3:
        fail("exit %d with --strict, expected 3" % p.returncode, p.stderr)
    rec = json.loads(p.stdout)
    found = rec["vision"]["ball_found_rate"]
    if found >= 0.9:
        fail("the tilted camera found the ball in %.3f of frames: pick another fault" % found)
    w = rec.get("warnings", [])
    if len(w) != 1 or ("ball found in %.1f %%" % (100 * found)) not in w[0]:
        fail("no warning quoting the rate in the record", w)
    if "serve: warning: " + w[0] not in p.stderr:
        fail("no warning on stderr", p.stderr)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        lockstep_with_nobody(tmp)
        ctrl_c_mid_match(tmp)
        text_summary_names_external(tmp)
        if FEED == "vision":
            implausible_vision_feed(tmp)
    print("ok")


if __name__ == "__main__":
    main()
