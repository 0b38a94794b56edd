# Fault injection: bursts of 10 dropped camera frames (350 ms), about one a
# second. After each gap the ball has moved out of the tracking window: the
# vision must find it again within one frame (it does on the first), and the
# attacker still scores.
description: vision mode, 10-frame drop bursts at 1 per second, rolling ball intercept
seed: 27
mode: vision
duration_s: 10
referee: {two_halves: false}
faults: {drop_burst_per_s: 1.0, drop_burst_frames: 10}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
expect:
  goal_within_s: 9
  reacquire_within_frames: 1
