# Fault injection: latency spikes (the command delay jumps from 35 to 175 ms for
# 6 frames), about one a second, in a rolling-ball intercept. The controllers act
# on a prediction for the usual 35 ms and the attacker still scores (wheel limits:
# --check-invariants; the spikes themselves: tests/match/faults_test.cc).
description: truth mode, +140 ms latency spikes, rolling ball intercept
seed: 14
seeds: 40
duration_s: 10
referee: {two_halves: false}
faults: {latency_spike_per_s: 1.0, latency_spike_frames: 6, latency_spike_ms: 140}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/fault_latency_spikes.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  goal_within_s: 4.7   # p95 4.25 s (both) + 10 %
