# A match config (the README's `--config FILE`): the scenario schema without
# expect:. `soccerbench match --config config/examples/match.yaml --json`, and the
# same file for bench (`bench --config ... --matches 20`). Options given on the
# command line win over the file. Every key: tests/io/every_match_option.yaml.
seed: 7
mode: vision
duration_s: 120
latency_ms: 35
predictor: kalman
controllers: {yellow: fuzzy, blue: proportional}
arrival: {radius_cm: 1.7, heading_tol_deg: 0}
referee: {two_halves: true}
truth_noise: {pos_sigma_mm: 1, heading_sigma_deg: 0.5}
faults:
  drop_burst_per_s: 0.1      # a burst of dropped frames every 10 s on average
  drop_burst_frames: 3
