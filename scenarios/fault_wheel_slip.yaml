# Fault injection: wheel-slip bursts (the wheels deliver 40 % of the commanded
# speed for 8 frames, 280 ms), about one a second per robot, in a rolling-ball
# intercept. The controllers keep their commands within the wheel limits and the
# attacker still scores, later.
description: truth mode, wheel-slip bursts at 40 %, rolling ball intercept
seed: 14
duration_s: 10
referee: {two_halves: false}
faults: {slip_burst_per_s: 1.0, slip_burst_frames: 8, slip_fraction: 0.4}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
expect:
  goal_within_s: 9
