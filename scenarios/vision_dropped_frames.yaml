# A third of the frames never arrive: the predictor coasts through the gaps.
description: vision mode with 30 % dropped frames, rolling ball intercept
seed: 27
seeds: 10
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
  goal_within_s: 4.6   # p95 4.15 s (proportional) + 10 %
