# Blue's goalkeeper guards its goal; the attacker must aim away from it (step 5).
description: static ball, blue goalkeeper on its line, yellow attacker shoots past it
seed: 18
seeds: 40
duration_s: 10
referee: {two_halves: false}
ball: {pos: [0.30, 0.10]}
robots:
  - {robot: yellow1, pose: [-0.05, 0.0, 0]}
  - {robot: blue0, pose: [0.70, 0.0, 90]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/shot_around_goalkeeper.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  goal_within_s: 4.6   # p95 4.12 s (fuzzy) + 10 %
