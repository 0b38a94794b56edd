# Latency 0: the controllers act on the filter's estimate at the capture tick, and the
# predictor error is scored there (before 2026-12 it was never scored below 17 ms).
description: "the wall-bounce roll with no actuation latency (predictor scored at the capture tick)"
seed: 17
latency_ms: 0
duration_s: 10
referee: {two_halves: false}
ball: {pos: [0.10, 0.30], vel: [0.25, 0.80]}
robots:
  - {robot: yellow1, pose: [-0.30, -0.10, 0]}
expect:
  predictor_error_mm_p95_below: 8
  goal_within_s: 9
