# Landmark pixels clicked on a frame of config/examples/tilted_camera.yaml
# (soccerbench render --camera config/examples/tilted_camera.yaml --seed 5 --time 4):
# names only, world points from `soccerbench calibrate --list-landmarks`. Pixels
# carry about 0.3 px of click error. See docs/notes/calibrate_real_frame.md.
image_size: [640, 480]
points:
  - {name: centre_spot, u: 304.2, v: 240.7}
  - {name: centre_circle_top, u: 302.8, v: 180.9}
  - {name: centre_circle_bottom, u: 305.5, v: 302.4}
  - {name: centre_circle_left, u: 243.0, v: 242.0}
  - {name: centre_circle_right, u: 366.5, v: 238.1}
  - {name: centre_line_top, u: 300.2, v: 55.6}
  - {name: centre_line_bottom, u: 308.7, v: 447.3}
  - {name: goal_post_top_left, u: 78.9, v: 187.9}
  - {name: goal_post_top_left_wall_top, u: 73.5, v: 183.3}
  - {name: goal_area_corner_top_left, u: 124.5, v: 143.1}
  - {name: goal_area_line_top_left, u: 81.3, v: 144.7}
  - {name: corner_triangle_top_left_side, u: 105.3, v: 62.4}
  - {name: goal_post_top_right, u: 527.7, v: 175.8}
  - {name: goal_post_top_right_wall_top, u: 532.4, v: 171.5}
  - {name: goal_area_corner_top_right, u: 479.4, v: 133.5}
  - {name: goal_area_line_top_right, u: 523.6, v: 132.7}
  - {name: corner_triangle_top_right_side, u: 496.5, v: 50.7}
  - {name: goal_post_bottom_left, u: 73.2, v: 307.7}
  - {name: goal_post_bottom_left_wall_top, u: 67.9, v: 306.6}
  - {name: goal_area_corner_bottom_left, u: 118.7, v: 354.5}
  - {name: goal_area_line_bottom_left, u: 72.2, v: 354.1}
  - {name: corner_triangle_bottom_left_side, u: 91.6, v: 451.3}
  - {name: goal_post_bottom_right, u: 538.2, v: 295.6}
  - {name: goal_post_bottom_right_wall_top, u: 543.5, v: 294.4}
  - {name: goal_area_corner_bottom_right, u: 494.8, v: 344.3}
  - {name: goal_area_line_bottom_right, u: 541.4, v: 342.5}
  - {name: corner_triangle_bottom_right_side, u: 526.5, v: 440.1}
