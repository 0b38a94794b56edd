#!/usr/bin/env python3
"""A second implementation of the protocol: a Python team (Debian's
python3-protobuf, modules generated from our .proto files) plays
`soccerbench serve --sync --speed max`. It drives a robot to a pose with wheel
commands, places the ball by replacement, scores with a scripted shot, and
sends bad commands; the server's JSON record must count each.

usage: python_client_test.py SOCCERBENCH PY_PROTO_DIR
"""
import json
import math
import os
import socket
import subprocess
import sys
import tempfile

sys.path.insert(0, sys.argv[2])
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import packet_pb2  # noqa: E402  (generated)
import port_offset  # noqa: E402

BIN = sys.argv[1]
# An offset no other net test holds while this runs (two suites at once).
OFFSET, _LOCK = port_offset.claim()
IFACE = "127.0.0.1"
VISION = ("224.0.0.1", 10002 + OFFSET)
COMMANDS = (IFACE, 20011 + OFFSET)
TARGET = (0.30, 0.25)


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def vision_socket():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    s.bind(VISION)
    s.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP,
                 socket.inet_aton(VISION[0]) + socket.inet_aton(IFACE))
    s.settimeout(10.0)
    return s


def go_to(robot, target):
    """Unicycle law; wheel speeds in rad/s of FIRASim's 0.02 m wheel."""
    dx, dy = target[0] - robot.x, target[1] - robot.y
    dist = math.hypot(dx, dy)
    err = math.atan2(dy, dx) - robot.orientation
    err = math.atan2(math.sin(err), math.cos(err))
    v = 0.0 if dist < 0.01 else min(0.4, 2.0 * dist) * math.cos(err)
    w = 0.0 if dist < 0.01 else 4.0 * err
    half = 0.0325
    return (v - w * half) / 0.02, (v + w * half) / 0.02


def main():
    with tempfile.TemporaryDirectory() as tmp:
        cfg = os.path.join(tmp, "lone.yaml")
        with open(cfg, "w") as f:
            f.write("referee: {enabled: true, two_halves: false, stuck_s: 100}\n"
                    "ball: {pos: [0.0, -0.45]}\n"
                    "robots:\n  - {robot: yellow0, pose: [-0.4, 0.0, 0]}\n")
        rx = vision_socket()
        tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        server = subprocess.Popen(
            [BIN, "serve", "--config", cfg, "--yellow", "external", "--blue", "proportional",
             "--sync", "--speed", "max", "--duration", "8", "--stoppage-ms", "0",
             "--latency-ms", "0", "--port-offset", str(OFFSET), "--json"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        frames, placed_seen, reached, bad_sent = 0, False, None, False
        last_step, goals_yellow = -1, 0
        try:
            while True:
                try:
                    data, _ = rx.recvfrom(65536)
                except socket.timeout:
                    break
                env = packet_pb2.Environment()
                env.ParseFromString(data)
                if env.step == last_step:
                    continue  # a lockstep resend of frame 0: answered once
                last_step = env.step
                frames += 1
                goals_yellow = env.goals_yellow
                me = [r for r in env.frame.robots_yellow if r.robot_id == 0]
                if os.environ.get("SB_DEBUG") and env.step % 496 == 0 and me:
                    print(env.step, me[0].x, me[0].y, me[0].orientation)
                pkt = packet_pb2.Packet()
                if me:
                    left, right = go_to(me[0], TARGET)
                    c = pkt.cmd.robot_commands.add()
                    c.id, c.yellowteam, c.wheel_left, c.wheel_right = 0, True, left, right
                if 4000 <= env.step < 4016:
                    reached = (me[0].x, me[0].y) if me else None
                    pkt.replace.ball.x, pkt.replace.ball.y = 0.20, -0.30
                if 4400 <= env.step < 4416:
                    placed_seen = (abs(env.frame.ball.x - 0.20) < 2e-3
                                   and abs(env.frame.ball.y + 0.30) < 2e-3)
                if 5000 <= env.step < 5016:
                    # A shot into the +x goal, which yellow attacks.
                    pkt.replace.ball.x, pkt.replace.ball.y = 0.55, 0.0
                    pkt.replace.ball.vx = 1.5
                if 6000 <= env.step < 6016 and not bad_sent:
                    # NaN dropped, id 5 ignored, 500 rad/s saturated.
                    for rid, l, r in ((1, float("nan"), 0.0), (5, 1.0, 1.0), (2, 500.0, 0.0)):
                        b = pkt.cmd.robot_commands.add()
                        b.id, b.yellowteam, b.wheel_left, b.wheel_right = rid, True, l, r
                    bad_sent = True
                tx.sendto(pkt.SerializeToString(), COMMANDS)
            out, err = server.communicate(timeout=30)
        finally:
            if server.poll() is None:
                server.kill()
        if server.returncode != 0:
            fail("serve exited %d: %s" % (server.returncode, err))
        rec = json.loads(out)
        ext = rec["external"]["yellow"]
        print("frames", frames, "reached", reached, "external", ext)
        if frames < 450:
            fail("only %d frames for 8 s at 16 ms" % frames)
        if reached is None or math.hypot(reached[0] - TARGET[0], reached[1] - TARGET[1]) > 0.03:
            fail("robot not at the target: %s" % (reached,))
        if not placed_seen:
            fail("ball replacement not seen in the frames")
        if rec["home"]["goals"] != 1 or goals_yellow != 1:
            fail("scripted shot: record %d goals, frames %d" % (rec["home"]["goals"], goals_yellow))
        if ext["dropped"] != 1 or ext["ignored"] != 1 or ext["saturated"] != 1:
            fail("bad commands not counted: %s" % ext)
        if rec["external"]["ball_replacements"] != 2:
            fail("ball replacements: %s" % rec["external"])
        if ext["late"] != 0:
            fail("lockstep frames timed out: %s" % ext)
        if rec["home"]["controller"] != "external":
            fail("record does not mark the external side: %s" % rec["home"])
    print("ok")


if __name__ == "__main__":
    main()
