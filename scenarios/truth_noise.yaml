# Noisy ground truth (3 mm, 2 degrees) and 10 % missing measurements in truth mode.
description: static shot with measurement noise and missing frames (truth mode)
seed: 30
seeds: 40
duration_s: 6
referee: {two_halves: false}
truth_noise: {pos_sigma_mm: 3, heading_sigma_deg: 2, drop_rate: 0.1}
ball: {pos: [0.35, 0.05]}
robots:
  - {robot: yellow1, pose: [0.0, -0.10, 0]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/truth_noise.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  goal_within_s: 4.5    # p95 8.5 s (proportional, 15 s runs: 1 seed in 10 scores late or never): p80 4.05 s + 10 %
  touch_within_s: 4.2   # p95 3.76 s (proportional) + 10 %
# Of the seeds run, goals 35/40 (fuzzy) and 32/40 (proportional) pass, touches 38/40 and
# 37/40; the mins let one more seed fail.
min_rate: {goal_within_s: 0.6, touch_within_s: 0.75}
