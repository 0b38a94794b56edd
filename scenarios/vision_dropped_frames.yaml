# A third of the frames never arrive: the predictor coasts through the gaps, its
# estimate near the ball, and the attacker scores. The coasting error's tail (1 seed in
# 6 over 11 mm, up to 0.34 m) is the predictor's velocity after a kick (see
# fault_drop_bursts).
description: vision mode with 30 % dropped frames, rolling ball intercept
seed: 27
seeds: 20
mode: vision
duration_s: 10
referee: {two_halves: false}
camera: {drop_rate: 0.3}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 40 seeds per controller (soccerbench scenario scenarios/vision_dropped_frames.yaml --seeds 40 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  coasting_error_mm_p95_below: 11   # p80 8.5 mm (proportional) + 25 %: 34/40 seeds each (tail: a kick)
  goal_within_s: 4.6   # p95 4.15 s (proportional) + 10 %
# Of the 20 seeds run, 17 (fuzzy) and 16 (proportional) pass the coasting error; one
# more failure still passes.
min_rate: {coasting_error_mm_p95_below: 0.5}
