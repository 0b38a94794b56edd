# Static ball out on the wing: the shot must be angled into the goal.
# Known failure, now with both controllers: the attacker stalls in the align phase
# near the shooting point. Measured over 100 seeds in 30 s runs (2026-12-20, main
# e24e95a, where both controllers stop translating at 1.7 cm): fuzzy first goal
# 17.0-29.7 s (none in 12 seeds), proportional 9.5-29.6 s (none in 6); before
# e24e95a the proportional attacker scored within 7 s in 29 of 100 seeds (seed 13:
# 5.7 s). 7 s is the deadline a working attacker met (5.7 s + 20 %, rounded). Kept
# as a regression marker: XPASS (and so a failure) once 9 of the 10 seeds score
# within 7 s; then remove the controller from expect_fail_with.
description: static ball near the top wall, attacker coming from midfield
seed: 13
seeds: 10
duration_s: 8
referee: {two_halves: false}
ball: {pos: [0.40, 0.40]}
robots:
  - {robot: yellow1, pose: [-0.10, 0.10, 0]}
expect:
  goal_within_s: 7
min_rate: {goal_within_s: 0.5}  # 9 of 10 give 0.596, 8 of 10 0.490
expect_fail_with: {fuzzy: [goal_within_s], proportional: [goal_within_s]}
