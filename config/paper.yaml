# The paper's setting (Ryang, Choe & Sin, section 3): sample time T = 35 ms, the g-h
# predictor of eqs. (5)-(6), the bilinear image -> world map of section 2's eq. (2), the
# paper's gains (k_d = 0.85, k_a = 0.12, 0.2 for turning) without our creep floor, 3 v 3,
# 5-minute games. Use it with `--config config/paper.yaml` (match, bench) or as an
# ablation design's `config:`. What the paper leaves open keeps our default: 35 ms of
# actuation latency, the task's arrival at 1.70 cm for both controllers.
period_ms: 35
duration_s: 300
predictor: gh
calibration: bilinear
gains: {k_d: 0.85, k_a: 0.12, k_a_turn: 0.2, creep_speed_cmps: 0}
