# Blue's goalkeeper guards its goal; the attacker must aim away from it (step 5).
description: static ball, blue goalkeeper on its line, yellow attacker shoots past it
seed: 18
duration_s: 10
referee: {two_halves: false}
ball: {pos: [0.30, 0.10]}
robots:
  - {robot: yellow1, pose: [-0.05, 0.0, 0]}
  - {robot: blue0, pose: [0.70, 0.0, 90]}
expect:
  goal_within_s: 9
