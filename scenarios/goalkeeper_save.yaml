# A shot at yellow's goal: the goalkeeper tracks the predicted crossing point
# and keeps it out.
description: ball shot at the left goal at 1 m/s; yellow goalkeeper saves
seed: 19
seeds: 40
duration_s: 3
referee: {two_halves: false}
ball: {pos: [-0.25, 0.20], vel: [-1.0, -0.30]}
robots:
  - {robot: yellow0, pose: [-0.70, 0.0, 90]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/goalkeeper_save.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  no_goal_against: yellow
  touch_within_s: 0.7   # 0.455 s in every seed + 0.2 s
