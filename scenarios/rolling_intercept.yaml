# A ball rolling across the pitch: predict, intercept and shoot (steps 2-7).
description: ball rolling across midfield at 0.5 m/s, attacker intercepts and scores
seed: 14
seeds: 40
duration_s: 10
referee: {two_halves: false}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/rolling_intercept.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  goal_within_s: 4.6    # p95 4.14 s (both) + 10 %
  touch_within_s: 4.0   # p95 3.61 s (both) + 10 %
