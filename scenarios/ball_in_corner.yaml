# The ball rests against the corner triangle. The shooting point behind it is
# outside the pitch, so the attacker waits at the clamped point; the referee
# calls a free ball once the ball has been stuck for the stuck time (here 3 s
# instead of the rules' 10 s) and the attacker then plays it.
description: ball in the top-right corner, free ball, then the attacker plays it
seed: 24
duration_s: 10
referee: {two_halves: false, stuck_s: 3}
ball: {pos: [0.64, 0.54]}
robots:
  - {robot: yellow1, pose: [0.0, 0.0, 0]}
expect:
  free_ball_within_s: 3.5
  touch_within_s: 9
