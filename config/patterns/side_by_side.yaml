# Two rectangles side by side, long sides along the heading: the team colour on
# the robot's left half, the ID colour on its right half (5 mm apart). The
# heading is 90 degrees left of the direction ID -> team rectangle.
name: side_by_side
robot: {size_m: 0.075, height_m: 0.075}
ball_diameter_m: 0.0427
team: {shape: rect, size_m: [0.06, 0.025], offset_m: [0, 0.015]}
ids:
  0: [{shape: rect, size_m: [0.06, 0.025], offset_m: [0, -0.015], color: red}]
  1: [{shape: rect, size_m: [0.06, 0.025], offset_m: [0, -0.015], color: green}]
  2: [{shape: rect, size_m: [0.06, 0.025], offset_m: [0, -0.015], color: magenta}]
