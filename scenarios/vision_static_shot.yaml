# The static shot through the real loop: rendered frames, vision pipeline,
# calibration fitted from the field landmarks.
description: static shot in vision mode with the default camera imperfections
seed: 25
mode: vision
duration_s: 6
referee: {two_halves: false}
ball: {pos: [0.35, 0.05]}
robots:
  - {robot: yellow1, pose: [0.0, -0.10, 0]}
expect:
  goal_within_s: 5
  ball_error_mm_p95_below: 5
  ball_found_rate_above: 0.99
