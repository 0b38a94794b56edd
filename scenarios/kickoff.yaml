# Full 3 v 3 from the VSSS kickoff placement: the kicking team plays the ball first.
description: kickoff, both teams complete, 20 s
seed: 20
seeds: 20
duration_s: 20
start: kickoff
kicking_team: yellow
referee: {two_halves: false}
controllers: {yellow: fuzzy, blue: fuzzy}
# Limits: measured over 100 seeds per controller (soccerbench scenario scenarios/kickoff.yaml --seeds 100 --controller fuzzy|proportional),
# merged build of 2026-12-20 (main e24e95a); the margin beside each.
expect:
  touch_within_s: 0.4   # p95 0.18 s (both) + 10 %, at least 0.2 s
  shot_within_s: 0.4    # the kicker's first touch is the first shot: p95 0.18 s + 0.2 s
