# A ball nobody plays: the referee calls a free ball after the stuck time and
# places it on a free-ball mark; the attacker then plays it.
description: ball resting in the far corner area out of reach, free ball after 2 s
seed: 21
seeds: 40
duration_s: 6
referee: {two_halves: false, stuck_s: 2}
ball: {pos: [0.55, -0.50]}
robots:
  - {robot: yellow0, pose: [-0.70, 0.0, 90]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/free_ball.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  free_ball_within_s: 2.2   # 2.000 s in every seed (stuck_s: 2) + 10 %, at least 0.2 s
