model: homography
image_size: [640, 480]
rms_mm: 0
num_points: 35
homography: [0.0025, 0, -0.8, 0, -0.0025, 0.6, 0, 0, 1]
