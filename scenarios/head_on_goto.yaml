# Two robots driven straight at each other by their motion controllers (no
# strategy, no avoidance): a hard collision that must not tunnel or escape.
description: head-on collision of two robots swapping places
seed: 23
duration_s: 4
referee: {enabled: false}
ball: {pos: [0.5, -0.5]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0], goto: [0.30, 0.0, 0]}
  - {robot: blue1, pose: [0.30, 0.0, 180], goto: [-0.30, 0.0, 180]}
expect:
  robots_stay_inside: true
