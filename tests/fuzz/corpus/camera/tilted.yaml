width_px: 640
height_px: 480
position: [0.0, -0.3, 2.0]
tilt_deg: 8
fov_y_deg: 40
k1: -0.08
noise_sigma: 2
vignetting: 0.2
flicker: 0.05
exposure_s: 0.01
drop_rate: 0.1
palette: {ball: [255, 120, 0], yellow: [255, 230, 0]}
