# A tilted camera with radial distortion: the full camera calibration maps the
# ball at its own height; the shot still goes in.
description: camera tilted 6 degrees with k1 = -0.05, camera-model calibration
seed: 28
mode: vision
calibration: camera
duration_s: 6
referee: {two_halves: false}
camera: {tilt_deg: 6, k1: -0.05}
ball: {pos: [0.35, 0.05]}
robots:
  - {robot: yellow1, pose: [0.0, -0.10, 0]}
expect:
  ball_error_mm_p95_below: 6
  goal_within_s: 5
