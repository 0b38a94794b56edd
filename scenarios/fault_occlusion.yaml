# Fault injection, truth mode: a card follows the ball and hides it for 12 frames
# (420 ms) from 0.3 s into a rolling-ball intercept. The ball measurement is
# withheld, the predictor coasts and says so in each of those frames, the ball is
# measured again on the first frame after, and the attacker still scores.
description: truth mode, the ball hidden for 12 frames, the predictor coasts
seed: 14
duration_s: 10
referee: {two_halves: false}
faults:
  occlusions: [{at_s: 0.3, frames: 12}]
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
expect:
  coasting_error_mm_p95_below: 30
  goal_within_s: 9
