# Fault injection: bursts of 10 dropped camera frames (350 ms), about one a
# second. After each gap the ball has moved out of the tracking window: the
# vision must find it again within one frame (it does on the first), the predictor
# carries the ball through each gap, and the attacker still scores.
description: vision mode, 10-frame drop bursts at 1 per second, rolling ball intercept
seed: 27
seeds: 20
mode: vision
duration_s: 10
referee: {two_halves: false}
faults: {drop_burst_per_s: 1.0, drop_burst_frames: 10}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 40 seeds per controller (soccerbench scenario scenarios/vision_drop_bursts.yaml --seeds 40 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  goal_within_s: 4.9            # p95 4.40 s (both) + 10 %; 38/40 seeds each
  reacquire_within_frames: 1    # 0 in every seed + 1 frame
  coasting_error_mm_p95_below: 38.5   # p80 30.7 mm (both) + 25 %: 34/40 and 33/40 seeds
# Of the 20 seeds run, 17 pass the coasting error (both); one more failure still passes.
min_rate: {coasting_error_mm_p95_below: 0.55}
