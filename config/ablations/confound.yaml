# The comparison as it was, against the comparison with equal arrival. `arrival.rule` is
# a match-config path, so it applies to both teams: at `controller` each law stops where
# its own rule says (fuzzy 1.70 cm from its rule base, proportional 1.00 cm), as every
# headline before 2026-12-20 did; at `task` both stop at the task's 1.70 cm. The test
# team's motion law is the other factor; cell (fuzzy, controller) is the old headline,
# cell (fuzzy, task) the new one, and their interaction is what the confound added.
#   soccerbench ablate config/ablations/confound.yaml --jobs 2
description: the old confound (each law's own stop) against equal arrival, both teams
matches: 200
duration_s: 300
mode: truth
seed: 1
test: {controller: fuzzy}
reference: {controller: proportional}
factors:
  motion: [proportional, fuzzy]
  arrival.rule: [task, controller]
