# Static ball, yellow attacker shoots into the right-hand goal (+x).
description: static ball in front of the right goal; one yellow attacker behind it
seed: 11
seeds: 40
duration_s: 6
referee: {two_halves: false}
ball: {pos: [0.35, 0.05]}
robots:
  - {robot: yellow1, pose: [0.0, -0.10, 0]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/static_shot_right.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  goal_within_s: 4.4   # p95 3.99 s (fuzzy) + 10 %
  shot_within_s: 4.0   # p95 3.57 s (fuzzy) + 10 %
