# Full 3 v 3 from the VSSS kickoff placement: the kicking team plays the ball first.
description: kickoff, both teams complete, 20 s
seed: 20
duration_s: 20
start: kickoff
kicking_team: yellow
referee: {two_halves: false}
controllers: {yellow: fuzzy, blue: fuzzy}
expect:
  touch_within_s: 2
  shot_within_s: 15
