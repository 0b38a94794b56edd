# Fault injection: the attacker's battery goes out 0.2 s into a rolling-ball
# intercept. Its wheels get no drive from then on, so it stops where it is and
# nobody scores (the same set-up with power scores: rolling_intercept).
description: attacker's battery out at 0.2 s, it stops and the ball rolls on
seed: 14
duration_s: 6
referee: {two_halves: false}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
faults:
  battery_out_s: {yellow1: 0.2}
expect:
  battery_out_moves_below_m: 0.03
  no_goal: true
