# A ball rolling across the pitch: predict, intercept and shoot (steps 2-7).
description: ball rolling across midfield at 0.5 m/s, attacker intercepts and scores
seed: 14
duration_s: 10
referee: {two_halves: false}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
expect:
  goal_within_s: 9
  touch_within_s: 4
