# Fault injection, vision mode: the camera is knocked 0.5 s into a rolling-ball
# intercept (the picture moves 4 px right and 2 px down and turns 0.5 degrees) and
# is not recalibrated. The vision keeps finding the ball, off by about the bump
# (measured: p95 17.3 mm; 4 px x 2 px is 13.6 mm at the field plane, the turn adds
# up to 3 mm), and the attacker still scores.
description: vision mode, camera bumped at 0.5 s without recalibration
seed: 27
mode: vision
duration_s: 10
referee: {two_halves: false}
faults:
  camera_bump: {at_s: 0.5, shift_px: [4, 2], rot_deg: 0.5}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
expect:
  reacquire_within_frames: 1
  ball_found_rate_above: 0.9
  ball_error_mm_p95_below: 25
  goal_within_s: 9
