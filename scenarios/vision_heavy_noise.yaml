# Heavy pixel noise, flicker and vignetting: the colour classes and the
# region growing must still find the ball, and the shot still goes in.
description: vision under heavy noise (sigma 12), flicker 0.15 and vignetting 0.45
seed: 26
seeds: 10
mode: vision
duration_s: 8
referee: {two_halves: false}
camera: {noise_sigma: 12, flicker: 0.15, vignetting: 0.45}
ball: {pos: [0.30, -0.10]}
robots:
  - {robot: yellow1, pose: [-0.05, 0.05, 0]}
# Limits: measured over 40 seeds per controller (soccerbench scenario scenarios/vision_heavy_noise.yaml --seeds 40 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  ball_error_mm_p95_below: 3.5    # p95 over the seeds 2.21 mm (both) + 25 %, at least 1 mm
  ball_found_rate_above: 0.98     # 1.000 in every seed - 2 %
  goal_within_s: 4.3              # p95 3.87 s (both) + 10 %
