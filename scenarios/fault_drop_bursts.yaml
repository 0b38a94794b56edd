# Fault injection: bursts of 10 dropped frames (350 ms), about one a second, in
# truth mode. The predictor rolls the ball on through each gap (its estimate stays
# near the truth while it coasts), and the attacker still intercepts and scores.
# The tail of the coasting error (16 % of seeds over 56 mm, up to 1.25 m): after a
# kick the Kalman estimate can carry a wrong velocity into the next gap (e.g. seed
# 14237428793255831375, proportional: 1 m off after 10 blind frames; reported).
description: truth mode, 10-frame drop bursts at 1 per second, rolling ball intercept
seed: 14
seeds: 40
duration_s: 10
referee: {two_halves: false}
faults: {drop_burst_per_s: 1.0, drop_burst_frames: 10}
ball: {pos: [0.25, -0.40], vel: [0.0, 0.50]}
robots:
  - {robot: yellow1, pose: [-0.30, 0.0, 0]}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/fault_drop_bursts.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  goal_within_s: 4.8    # p95 4.31 s (both) + 10 %; 98/100 seeds each
  coasting_error_mm_p95_below: 56.5   # p80 45 mm (fuzzy) + 25 %: 84/100 seeds each (the tail: see below)
# 39/40 (fuzzy) and 35/40 (both) of the seeds run pass; one more failure each still passes.
min_rate: {goal_within_s: 0.8, coasting_error_mm_p95_below: 0.7}
