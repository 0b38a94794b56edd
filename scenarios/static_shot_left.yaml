# The same from the other side: blue attacks the left-hand goal (-x).
description: static ball in front of the left goal; one blue attacker behind it
seed: 12
seeds: 40
test_team: blue
duration_s: 6
referee: {two_halves: false}
controllers: {blue: fuzzy}
ball: {pos: [-0.35, -0.05]}
robots:
  - {robot: blue1, pose: [0.0, 0.10, 180]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/static_shot_left.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  goal_within_s: {team: blue, s: 4.4}   # p95 3.95 s (both) + 10 %
