# A shot at yellow's goal: the goalkeeper tracks the predicted crossing point
# and keeps it out.
description: ball shot at the left goal at 1 m/s; yellow goalkeeper saves
seed: 19
duration_s: 3
referee: {two_halves: false}
ball: {pos: [-0.25, 0.20], vel: [-1.0, -0.30]}
robots:
  - {robot: yellow0, pose: [-0.70, 0.0, 90]}
expect:
  no_goal_against: yellow
  touch_within_s: 1.5
