fov_y_deg: 45
