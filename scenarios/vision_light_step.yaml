# Fault injection, vision mode: the light drops to half (light_gain x 0.5) 0.5 s
# into a rolling-ball intercept. The vision finds the ball in the frame of the
# step or the next, and the attacker still scores.
description: vision mode, light halved at 0.5 s, rolling ball intercept
seed: 27
mode: vision
duration_s: 10
referee: {two_halves: false}
faults:
  light_step: {at_s: 0.5, gain: 0.5}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
expect:
  reacquire_within_frames: 1
  ball_found_rate_above: 0.9
  goal_within_s: 9
