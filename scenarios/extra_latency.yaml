# Four frames (140 ms) of actuation latency: the predictor's latency
# compensation has to carry the rolling-ball interception.
description: rolling ball intercept with 140 ms actuation latency
seed: 29
duration_s: 10
latency_ms: 140
referee: {two_halves: false}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
expect:
  goal_within_s: 9
