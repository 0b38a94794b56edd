# Three stripes across the robot, 16 mm wide and 6 mm apart: the team colour at
# the back, then two ID stripes; the id is the ordered pair of stripe colours.
name: stripes
robot: {size_m: 0.075, height_m: 0.075}
ball_diameter_m: 0.0427
team: {shape: rect, size_m: [0.016, 0.066], offset_m: [-0.022, 0]}
ids:
  0: [{shape: rect, size_m: [0.016, 0.066], offset_m: [0, 0], color: red},
      {shape: rect, size_m: [0.016, 0.066], offset_m: [0.022, 0], color: cyan}]
  1: [{shape: rect, size_m: [0.016, 0.066], offset_m: [0, 0], color: cyan},
      {shape: rect, size_m: [0.016, 0.066], offset_m: [0.022, 0], color: red}]
  2: [{shape: rect, size_m: [0.016, 0.066], offset_m: [0, 0], color: light_green},
      {shape: rect, size_m: [0.016, 0.066], offset_m: [0.022, 0], color: magenta}]
