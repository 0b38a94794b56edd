# Fault injection, vision mode: the colours drift from the start (hue 30 degrees
# and gain -0.3 a minute, so -5 degrees and x 0.95 by the end of 10 s). The vision
# still finds the ball where it is (measured: p95 1.1 mm) and the attacker scores.
# The same drift breaks the vision between 30 and 40 s (docs/RELIABILITY.md).
description: vision mode, hue and gain drifting, rolling ball intercept
seed: 27
mode: vision
duration_s: 10
referee: {two_halves: false}
faults:
  color_drift: {hue_deg_per_min: -30, gain_per_min: -0.3}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
expect:
  ball_found_rate_above: 0.9
  ball_error_mm_p95_below: 5
  goal_within_s: 9
