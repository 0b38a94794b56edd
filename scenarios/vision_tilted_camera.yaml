# A tilted camera with radial distortion: the full camera calibration maps the
# ball at its own height; the shot still goes in.
description: camera tilted 6 degrees with k1 = -0.05, camera-model calibration
seed: 28
seeds: 10
mode: vision
calibration: camera
duration_s: 6
referee: {two_halves: false}
camera: {tilt_deg: 6, k1: -0.05}
ball: {pos: [0.35, 0.05]}
robots:
  - {robot: yellow1, pose: [0.0, -0.10, 0]}
# Limits: measured over 40 seeds per controller (soccerbench scenario scenarios/vision_tilted_camera.yaml --seeds 40 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  ball_error_mm_p95_below: 2.5   # p95 over the seeds 1.53 mm (both) + 25 %, at least 1 mm
  goal_within_s: 4.2             # p95 3.74 s (both) + 10 %
