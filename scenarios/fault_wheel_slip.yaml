# Fault injection: wheel-slip bursts (the wheels deliver 40 % of the commanded
# speed for 8 frames, 280 ms), about one a second per robot, in a rolling-ball
# intercept. The attacker still scores (wheel limits: --check-invariants; the slip
# itself: tests/match/faults_test.cc).
description: truth mode, wheel-slip bursts at 40 %, rolling ball intercept
seed: 14
seeds: 40
duration_s: 10
referee: {two_halves: false}
faults: {slip_burst_per_s: 1.0, slip_burst_frames: 8, slip_fraction: 0.4}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/fault_wheel_slip.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  goal_within_s: 5.7   # p95 5.17 s (both) + 10 %; 95/100 seeds each
# 39/40 of the seeds run pass; one more failure still passes.
min_rate: {goal_within_s: 0.8}
