# Which part of the comparison is the motion law and which the stopping radius? Motion law
# x the test team's arrival radius, 2 x 2 = 4 cells, each a paired
# bench against a proportional reference team that stops at the default 1.70 cm.
# The old headline (fuzzy stopping at 1.70 cm v proportional at 1.00 cm) is the contrast
# of cell (fuzzy, 1.7) with cell (proportional, 1.0).
#   soccerbench ablate config/ablations/motion_arrival.yaml --mode vision --matches 100 --jobs 2
description: motion law x arrival radius in the default setting (the 2 x 2 of arrival.yaml without the predictor; vision runs)
matches: 200
duration_s: 300
mode: truth
seed: 1
test: {controller: fuzzy}
reference: {controller: proportional}
factors:
  motion: [proportional, fuzzy]
  arrival_cm: [1.7, 1.0]
