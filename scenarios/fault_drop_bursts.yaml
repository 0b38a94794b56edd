# Fault injection: bursts of 10 dropped frames (350 ms), about one a second, in
# truth mode. The predictor coasts through each gap, the measurement returns on
# the first frame after it, and the attacker still intercepts and scores.
description: truth mode, 10-frame drop bursts at 1 per second, rolling ball intercept
seed: 14
duration_s: 10
referee: {two_halves: false}
faults: {drop_burst_per_s: 1.0, drop_burst_frames: 10}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
expect:
  goal_within_s: 9
  coasting_error_mm_p95_below: 80
