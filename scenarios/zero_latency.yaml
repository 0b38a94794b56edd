# Latency 0: the controllers act on the filter's estimate at the capture tick, and the
# predictor error is scored there (before 2026-12 it was never scored below 17 ms).
description: "the wall-bounce roll with no actuation latency (predictor scored at the capture tick)"
seed: 17
seeds: 40
latency_ms: 0
duration_s: 10
referee: {two_halves: false}
ball: {pos: [0.10, 0.30], vel: [0.25, 0.80]}
robots:
  - {robot: yellow1, pose: [-0.30, -0.10, 0]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/zero_latency.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  predictor_error_mm_p95_below: 5    # p95 over the seeds 3.90 mm (both) + 25 %
  goal_within_s: 5.8                # p95 5.23 s (proportional) + 10 %
