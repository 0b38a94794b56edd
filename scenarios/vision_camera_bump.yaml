# Fault injection, vision mode: the camera is knocked 0.5 s into a rolling-ball
# intercept (the picture moves 4 px right and 2 px down and turns 0.5 degrees) and
# is not recalibrated. The vision keeps finding the ball, off by about the bump
# (measured: p95 17.3 mm; 4 px x 2 px is 13.6 mm at the field plane, the turn adds
# up to 3 mm), and the attacker still scores.
description: vision mode, camera bumped at 0.5 s without recalibration
seed: 27
seeds: 10
mode: vision
duration_s: 10
referee: {two_halves: false}
faults:
  camera_bump: {at_s: 0.5, shift_px: [4, 2], rot_deg: 0.5}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 40 seeds per controller (soccerbench scenario scenarios/vision_camera_bump.yaml --seeds 40 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  reacquire_within_frames: 1   # 0 in every seed + 1 frame
  ball_found_rate_above: 0.98   # 1.000 in every seed - 2 %
  ball_error_mm_p95_below: 22   # p95 over the seeds 17.51 mm (fuzzy) + 25 %
  goal_within_s: 4.5            # p95 4.03 s (both) + 10 %
