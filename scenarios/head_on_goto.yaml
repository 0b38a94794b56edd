# Two robots driven straight at each other by their motion controllers (no
# strategy, no avoidance): a hard collision that must not tunnel or escape.
# They must meet (no robot passes through the other), their bodies must not
# sink into each other, and both stay on the pitch.
description: head-on collision of two robots swapping places
seed: 23
duration_s: 4
referee: {enabled: false}
ball: {pos: [0.5, -0.5]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0], goto: [0.30, 0.0, 0]}
  - {robot: blue1, pose: [0.30, 0.0, 180], goto: [-0.30, 0.0, 180]}
expect:
  robot_contact_within_s: 1.5
  robot_overlap_mm_below: 3
  robots_stay_inside: true
