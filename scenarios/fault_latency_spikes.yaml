# Fault injection: latency spikes (the command delay jumps from 35 to 175 ms for
# 6 frames), about one a second, in a rolling-ball intercept. The controllers act
# on a prediction for the usual 35 ms, keep their commands within the wheel
# limits, and the attacker still scores.
description: truth mode, +140 ms latency spikes, rolling ball intercept
seed: 14
duration_s: 10
referee: {two_halves: false}
faults: {latency_spike_per_s: 1.0, latency_spike_frames: 6, latency_spike_ms: 140}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
expect:
  goal_within_s: 9
