# The headline in the paper's setting: the test team's motion law alone, against the
# proportional reference, both stopping at the task's 1.70 cm. Two cells; the vision-mode
# run of the paper preset:
#   soccerbench ablate config/ablations/paper_motion.yaml --mode vision --matches 100 --jobs 2
description: motion law in the paper preset, equal arrival (vision runs)
config: ../paper.yaml
matches: 200
duration_s: 300
mode: truth
seed: 1
test: {controller: fuzzy}
reference: {controller: proportional}
factors:
  motion: [proportional, fuzzy]
