# Fault injection, vision mode: a grey card held over the pitch (a rectangle in
# world coordinates, 2 ball radii up) for the first 1.4 s; the rolling ball passes
# under it. While the whole ball is under the card the vision finds no ball and
# the predictor coasts; the vision finds it again within 4 frames of it coming
# out (measured: 3), and the attacker still scores.
description: vision mode, the rolling ball passes under a card, the predictor coasts
seed: 27
seeds: 10
mode: vision
duration_s: 10
referee: {two_halves: false}
faults:
  occlusions: [{at_s: 0.0, frames: 40, rect_m: [0.12, -0.33, 0.38, -0.12]}]
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 40 seeds per controller (soccerbench scenario scenarios/vision_occlusion.yaml --seeds 40 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  coasts_while_occluded: true
  reacquire_within_frames: 4   # 3 in every seed + 1 frame
  coasting_error_mm_p95_below: 5   # p95 over the seeds 3.87 mm (both) + 25 %, at least 1 mm
  goal_within_s: 4.6            # p95 4.14 s (proportional) + 10 %
