# The static shot through the real loop: rendered frames, vision pipeline,
# calibration fitted from the field landmarks.
description: static shot in vision mode with the default camera imperfections
seed: 25
seeds: 10
mode: vision
duration_s: 6
referee: {two_halves: false}
ball: {pos: [0.35, 0.05]}
robots:
  - {robot: yellow1, pose: [0.0, -0.10, 0]}
# Limits: measured over 40 seeds per controller (soccerbench scenario scenarios/vision_static_shot.yaml --seeds 40 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  goal_within_s: 4.2              # p95 3.74 s (both) + 10 %
  ball_error_mm_p95_below: 3    # p95 over the seeds 1.61 mm (both) + 25 %, at least 1 mm
  ball_found_rate_above: 0.98     # 1.000 in every seed - 2 %
