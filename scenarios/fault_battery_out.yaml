# Fault injection: the attacker's battery goes out 0.2 s into a rolling-ball
# intercept. Its wheels get no drive from then on, so it stops where it is and
# nobody scores (the same set-up with power scores: rolling_intercept).
description: attacker's battery out at 0.2 s, it stops and the ball rolls on
seed: 14
seeds: 40
duration_s: 6
referee: {two_halves: false}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
faults:
  battery_out_s: {yellow1: 0.2}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/fault_battery_out.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  battery_out_moves_below_m: 0.03   # 9 mm in every seed (its momentum when the drive stops)
  no_goal: true
