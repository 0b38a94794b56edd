# What of the fuzzy controller earns goals once arrival is equal? With its backward rules
# replaced by forward ones and no Near band above the arrival radius, the rule base is the
# forward sub-controller everywhere outside the radius, which is the proportional law
# (eq. 2 and eq. 10 are the same law; FuzzyAblationTest checks it): cell (false, 0) plays
# the reference's own law, and the other cells add the fuzzy parts one at a time.
#   soccerbench ablate config/ablations/fuzzy_parts.yaml --jobs 2 --plot fuzzy_parts.png
description: the fuzzy controller's backward rules and turn blend, against a proportional reference
matches: 200
duration_s: 300
mode: truth
seed: 1
test: {controller: fuzzy}
reference: {controller: proportional}
factors:
  fuzzy_backward: [true, false]
  fuzzy_near_band_cm: [0.05, 0]
