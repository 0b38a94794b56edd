# Fault injection, truth mode: a card follows the ball and hides it for 12 frames
# (420 ms) from 0.3 s into a rolling-ball intercept. The predictor rolls the ball on
# under the card (within a few mm of the truth), and the attacker still scores.
# (That the measurement is withheld and the predictor coasts is the injector's own
# test: tests/match/faults_test.cc.)
description: truth mode, the ball hidden for 12 frames, the predictor coasts
seed: 14
seeds: 40
duration_s: 10
referee: {two_halves: false}
faults:
  occlusions: [{at_s: 0.3, frames: 12}]
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/fault_occlusion.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  coasting_error_mm_p95_below: 5.5   # p95 4.22 mm (both) + 25 %
  goal_within_s: 4.6                 # p95 4.14 s (both) + 10 %
