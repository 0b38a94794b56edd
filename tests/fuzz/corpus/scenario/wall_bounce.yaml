# The ball bounces off the top wall: the predictor must roll its estimate
# through the bounce, and the attacker still scores.
description: ball rolling into the top wall at 0.8 m/s, then played
seed: 17
duration_s: 10
referee: {two_halves: false}
ball: {pos: [0.10, 0.30], vel: [0.25, 0.80]}
robots:
  - {robot: yellow1, pose: [-0.30, -0.10, 0]}
expect:
  predictor_error_mm_p95_below: 25
  goal_within_s: 9
