# Fault injection, vision mode: the light drops to half (light_gain x 0.5) 0.5 s
# into a rolling-ball intercept. The vision finds the ball in the frame of the
# step or the next, and the attacker still scores.
description: vision mode, light halved at 0.5 s, rolling ball intercept
seed: 27
seeds: 10
mode: vision
duration_s: 10
referee: {two_halves: false}
faults:
  light_step: {at_s: 0.5, gain: 0.5}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 40 seeds per controller (soccerbench scenario scenarios/vision_light_step.yaml --seeds 40 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  reacquire_within_frames: 1   # 0 in every seed + 1 frame
  ball_found_rate_above: 0.98     # 1.000 in every seed - 2 %
  goal_within_s: 4.6              # p95 4.14 s (proportional) + 10 %
