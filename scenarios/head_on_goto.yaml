# Two robots driven straight at each other by their motion controllers (no
# strategy, no avoidance): a hard collision that must not tunnel or escape.
# They must meet (no robot passes through the other), their bodies must not
# sink into each other, and both stay on the pitch.
description: head-on collision of two robots swapping places
seed: 23
seeds: 40
duration_s: 4
referee: {enabled: false}
ball: {pos: [0.5, -0.5]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0], goto: [0.30, 0.0, 0]}
  - {robot: blue1, pose: [0.30, 0.0, 180], goto: [-0.30, 0.0, 180]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/head_on_goto.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  robot_contact_within_s: 1.0   # 0.735 s in every seed + 10 %, at least 0.2 s
  robot_overlap_mm_below: 1     # deepest -0.17 mm (never closer than touching); 1 mm of contact slop
  robots_stay_inside: true
