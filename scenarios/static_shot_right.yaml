# Static ball, yellow attacker shoots into the right-hand goal (+x).
description: static ball in front of the right goal; one yellow attacker behind it
seed: 11
duration_s: 6
referee: {two_halves: false}
ball: {pos: [0.35, 0.05]}
robots:
  - {robot: yellow1, pose: [0.0, -0.10, 0]}
expect:
  goal_within_s: 5
  shot_within_s: 4
