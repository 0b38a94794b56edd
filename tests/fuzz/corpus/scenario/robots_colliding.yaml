# Two attackers go for the same ball from opposite sides and collide; the
# physics keeps them on the pitch and play goes on.
description: yellow and blue attackers meet at a ball on the centre spot
seed: 22
duration_s: 8
referee: {two_halves: false}
controllers: {yellow: fuzzy, blue: fuzzy}
ball: {pos: [0.0, 0.0]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
  - {robot: blue1, pose: [0.30, 0.0, 180]}
expect:
  touch_within_s: 2
  robots_stay_inside: true
