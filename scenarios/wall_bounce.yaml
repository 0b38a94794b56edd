# The ball bounces off the top wall: the predictor must roll its estimate
# through the bounce, and the attacker still scores.
description: ball rolling into the top wall at 0.8 m/s, then played
seed: 17
seeds: 40
duration_s: 10
referee: {two_halves: false}
ball: {pos: [0.10, 0.30], vel: [0.25, 0.80]}
robots:
  - {robot: yellow1, pose: [-0.30, -0.10, 0]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/wall_bounce.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  predictor_error_mm_p95_below: 10   # p95 over the seeds 7.72 mm (fuzzy) + 25 %
  goal_within_s: 6.0                # p95 5.37 s (both) + 10 %
