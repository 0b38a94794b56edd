# Target at the robot's own position, heading 90 degrees away: a turn in place
# (eqs. 15-16). Both controllers must manage it.
description: turn in place by +90 degrees
seed: 16
seeds: 40
duration_s: 3
referee: {enabled: false}
ball: {pos: [0.5, -0.5]}
robots:
  - {robot: yellow1, pose: [0.0, 0.0, 0], goto: [0.0, 0.0, 90]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/turn_in_place.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  robot_reaches_pose_within_s: {robot: yellow1, pose: [0.0, 0.0, 90], tol_m: 0.02, tol_deg: 6, s: 1.0}   # 0.770 s in every seed + 0.2 s
