# The robot starts facing away from a target 30 cm behind it (same heading).
# The fuzzy controller blends in the backward sub-controller (eqs. 11-14) and
# reverses onto the pose; the proportional one drives forward only, so it
# turns round, drives, and turns back at the target: too late.
# Measured over 100 seeds (2026-12-20, main e24e95a): the fuzzy controller is
# bimodal. In 19 seeds it reverses onto the pose (2.52-2.80 s); in the other 81
# it does not (4.4-4.8 s, slower than the proportional one's 3.99-6.58 s). So the
# check is a rate: reversing in at least 10 % of seeds (19/100 give a Wilson lower
# bound of 0.125); without the backward sub-controller it never reverses. The
# heading tolerance is loose because the fuzzy controller spins a full turn once it
# is Near the target (reported to the controller owner, with the bimodality).
description: target 30 cm behind the robot with the same heading (backward motion)
seed: 15
seeds: 100
duration_s: 4
referee: {enabled: false}
ball: {pos: [0.5, -0.5]}
robots:
  - {robot: yellow1, pose: [0.15, 0.0, 0], goto: [-0.15, 0.0, 0]}
# Limit: soccerbench scenario scenarios/facing_away.yaml --seeds 100 --controller fuzzy|proportional
expect:
  # the reversing seeds' max 2.80 s + 10 %
  robot_reaches_pose_within_s: {robot: yellow1, pose: [-0.15, 0.0, 0], tol_m: 0.03, tol_deg: 30, s: 3.1}
min_rate: {robot_reaches_pose_within_s: 0.1}
expect_fail_with: {proportional: [robot_reaches_pose_within_s]}  # never before 3.99 s
