# Noisy ground truth (3 mm, 2 degrees) and 10 % missing measurements in truth mode.
description: static shot with measurement noise and missing frames (truth mode)
seed: 30
duration_s: 6
referee: {two_halves: false}
truth_noise: {pos_sigma_mm: 3, heading_sigma_deg: 2, drop_rate: 0.1}
ball: {pos: [0.35, 0.05]}
robots:
  - {robot: yellow1, pose: [0.0, -0.10, 0]}
expect:
  goal_within_s: 5
  touch_within_s: 4.5
