# The same from the other side: blue attacks the left-hand goal (-x).
description: static ball in front of the left goal; one blue attacker behind it
seed: 12
test_team: blue
duration_s: 6
referee: {two_halves: false}
controllers: {blue: fuzzy}
ball: {pos: [-0.35, -0.05]}
robots:
  - {robot: blue1, pose: [0.0, 0.10, 180]}
expect:
  goal_within_s: {team: blue, s: 5}
