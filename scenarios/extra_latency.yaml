# Four frames (140 ms) of actuation latency: the predictor's latency
# compensation has to carry the rolling-ball interception.
description: rolling ball intercept with 140 ms actuation latency
seed: 29
seeds: 40
duration_s: 10
latency_ms: 140
referee: {two_halves: false}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/extra_latency.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  goal_within_s: 3.6   # p95 3.22 s (both) + 10 %
