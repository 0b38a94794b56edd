# Static ball out on the wing: the shot must be angled into the goal.
# Known failure (2026-12-13): with the fuzzy controller the attacker stalls in
# the align phase near the shooting point and scores only after ~16 s (the
# proportional one scores at ~5.7 s). Kept as a regression marker: remove
# `fuzzy` from expect_fail_with once the controller reaches the dash tolerance.
description: static ball near the top wall, attacker coming from midfield
seed: 13
duration_s: 8
referee: {two_halves: false}
ball: {pos: [0.40, 0.40]}
robots:
  - {robot: yellow1, pose: [-0.10, 0.10, 0]}
expect:
  goal_within_s: 7
expect_fail_with: {fuzzy: [goal_within_s]}
