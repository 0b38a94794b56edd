# Fault injection, vision mode: the colours drift from the start (hue 30 degrees
# and gain -0.3 a minute, so -5 degrees and x 0.95 by the end of 10 s). The vision
# still finds the ball where it is (measured: p95 1.1 mm) and the attacker scores.
# The same drift breaks the vision between 30 and 40 s (docs/RELIABILITY.md).
description: vision mode, hue and gain drifting, rolling ball intercept
seed: 27
seeds: 10
mode: vision
duration_s: 10
referee: {two_halves: false}
faults:
  color_drift: {hue_deg_per_min: -30, gain_per_min: -0.3}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 40 seeds per controller (soccerbench scenario scenarios/vision_color_drift.yaml --seeds 40 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  ball_found_rate_above: 0.98     # 1.000 in every seed - 2 %
  ball_error_mm_p95_below: 2.5    # p95 over the seeds 1.19 mm (proportional) + 25 %, at least 1 mm
  goal_within_s: 4.6              # p95 4.11 s (fuzzy) + 10 %
