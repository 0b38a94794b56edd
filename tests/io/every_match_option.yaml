# Every key io::ReadMatchOptions reads (a match config's keys: `match --config`,
# `bench --config`, scenarios), each once, with a value away from its default and its
# limits. tests/io/record_test.cc checks that the reader asks for exactly these keys and
# that changing any one value changes the run identity (io::RunJson): a key added to the
# reader fails it until it is listed here, and then until the run record carries it.
mode: vision
duration_s: 120.5
period_ms: 30
latency_ms: 40
forecast_steps: 20
yellow_defends_left: false
predictor: gh
calibration: bilinear
controllers: {yellow: proportional, blue: fuzzy}
keeper_controllers: {yellow: fuzzy, blue: proportional}
gains: {k_d: 0.9, k_a: 0.13, k_a_turn: 0.25, creep_speed_cmps: 4.5, creep_gain_per_s: 1.5,
        arrive_radius_cm: 1.25, near_band_cm: 0.1}
arrival: {rule: controller, radius_cm: 2.5, heading_tol_deg: 3.5}
referee: {enabled: true, two_halves: false, switch_sides_at_half: true, stuck_s: 4.5}
camera:
  noise_sigma: 3.5
  vignetting: 0.3
  flicker: 0.05
  exposure_s: 0.01
  drop_rate: 0.1
  tilt_deg: 5.5
  k1: -0.05
  width_px: 800
  height_px: 600
  position: [0.05, -0.1, 2.1]
  roll_deg: 1.5
  yaw_deg: -2.5
  fov_y_deg: 41.5
  k2: 0.01
  lighting_gradient: 0.1
  light_gain: 0.9
  max_blur_samples: 12
  palette:
    field: [5, 6, 7]
    line: [250, 251, 252]
    wall: [40, 41, 42]
    wall_top: [190, 191, 192]
    surround: [80, 81, 82]
    robot_top: [10, 11, 12]
    robot_side: [50, 51, 52]
    ball: [250, 110, 5]
    teal: [0, 128, 128]
truth_noise: {pos_sigma_mm: 2.5, heading_sigma_deg: 1.5, drop_rate: 0.05}
faults:
  drop_burst_per_s: 0.5
  drop_burst_frames: 3
  battery_out_s: {yellow0: 90.5, yellow1: 91.5, yellow2: 92.5, blue0: 93.5, blue1: 94.5, blue2: 95.5}
  remove_s: {yellow0: 100.5, yellow1: 101.5, yellow2: 102.5, blue0: 103.5, blue1: 104.5, blue2: 105.5}
  occlusions:
    - {at_s: 10.5, frames: 4, rect_m: [-0.2, -0.1, 0.2, 0.1]}
    - {at_s: 20.5, frames: 6}
  slip_burst_per_s: 0.2
  slip_burst_frames: 5
  slip_fraction: 0.5
  latency_spike_per_s: 0.3
  latency_spike_frames: 4
  latency_spike_ms: 70
  light_step: {at_s: 30.5, gain: 0.7}
  camera_bump: {at_s: 40.5, shift_px: [3.5, -2.5], rot_deg: 1.5}
  color_drift: {hue_deg_per_min: 2.5, gain_per_min: 0.05}
start: placed
kicking_team: blue
ball: {pos: [0.1, -0.2], vel: [0.5, 0.25]}
robots:
  - {robot: yellow1, active: true, pose: [-0.3, 0.2, 30], vel: [0.1, 0.05, 20],
     goto: [0.3, -0.1, 90], controller: fuzzy}
  - {robot: blue0, active: true, pose: [0.4, 0.3, -150], vel: [-0.1, 0.02, -10],
     goto: [-0.2, 0.25, 170], controller: proportional}
