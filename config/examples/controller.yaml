# A controller file (what `soccerbench tune --out` writes, and `--home-config` /
# `--away-config` read): the motion law, its gains and the arrival rule. A fuzzy
# file may name its rule base (`fll: my_rules.fll`, relative to this file).
controller: fuzzy
gains:
  k_d: 0.85            # distance gain, (cm/s)/cm, eqs. (10), (14)
  k_a: 0.12            # heading gain while driving, (cm/s)/deg
  k_a_turn: 0.2        # heading gain when turning in place, (cm/s)/deg, eq. (16)
  creep_speed_cmps: 3  # least speed near the target (default 5; 0: the paper's law)
  creep_gain_per_s: 1  # (default 2)
arrival: {rule: task, radius_cm: 1.7, heading_tol_deg: 0}
