# The ball rests against the corner triangle. The shooting point behind it is
# outside the pitch, so the attacker waits at the clamped point; the referee
# calls a free ball once the ball has been stuck for the stuck time (here 3 s
# instead of the rules' 10 s) and the attacker then plays it.
description: ball in the top-right corner, free ball, then the attacker plays it
seed: 24
seeds: 40
duration_s: 10
referee: {two_halves: false, stuck_s: 3}
ball: {pos: [0.64, 0.54]}
robots:
  - {robot: yellow1, pose: [0.0, 0.0, 0]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/ball_in_corner.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  free_ball_within_s: 3.3      # 3.000 s in every seed (stuck_s: 3) + 10 %, at least 0.2 s
  touch_within_s: 8.9          # p95 8.09 s (both) + 10 %
