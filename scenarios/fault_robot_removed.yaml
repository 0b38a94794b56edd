# Fault injection: the attacker is taken off the pitch 0.2 s into a rolling-ball
# intercept (the set-up of rolling_intercept, which scores). It is gone from the
# pitch and from the vision from then on, and nobody scores.
description: attacker removed at 0.2 s, the ball rolls on and nobody scores
seed: 14
seeds: 40
duration_s: 6
referee: {two_halves: false}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
faults:
  remove_s: {yellow1: 0.2}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/fault_robot_removed.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  removed_robots_gone: true
  no_goal: true
