# Two attackers go for the same ball from opposite sides and collide; the
# physics keeps them on the pitch and play goes on. Yellow wins the ball in
# most seeds (blue in about 1 in 7).
description: yellow and blue attackers meet at a ball on the centre spot
seed: 22
seeds: 40
duration_s: 8
referee: {two_halves: false}
controllers: {yellow: fuzzy, blue: fuzzy}
ball: {pos: [0.0, 0.0]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
  - {robot: blue1, pose: [0.30, 0.0, 180]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/robots_colliding.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  touch_within_s: 2.2           # p95 8.8 s (20 s runs: blue wins the ball in 14 % of seeds): p80 1.93 s + 10 %
  robot_contact_within_s: 2.5   # p95 2.24 s + 10 %
  robots_stay_inside: true
# 36/40 of the seeds run pass the touch; one more failure still passes.
min_rate: {touch_within_s: 0.7}
