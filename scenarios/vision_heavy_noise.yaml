# Heavy pixel noise, flicker and vignetting: the colour classes and the
# region growing must still find the ball, and the shot still goes in.
description: vision under heavy noise (sigma 12), flicker 0.15 and vignetting 0.45
seed: 26
mode: vision
duration_s: 8
referee: {two_halves: false}
camera: {noise_sigma: 12, flicker: 0.15, vignetting: 0.45}
ball: {pos: [0.30, -0.10]}
robots:
  - {robot: yellow1, pose: [-0.05, 0.05, 0]}
expect:
  ball_error_mm_p95_below: 8
  ball_found_rate_above: 0.95
  goal_within_s: 7
