# soccerbench's own pattern (the built-in default): a 30 mm square of the team
# colour behind the centre and one 30 mm ID square ahead of it, red, green or
# magenta. Heading = direction team square -> ID square.
# Offsets are in the robot frame (x ahead, y to the left), metres.
name: soccerbench
robot: {size_m: 0.075, height_m: 0.075}
ball_diameter_m: 0.0427
team: {shape: rect, size_m: [0.03, 0.03], offset_m: [-0.0175, 0]}
ids:
  0: [{shape: rect, size_m: [0.03, 0.03], offset_m: [0.0175, 0], color: red}]
  1: [{shape: rect, size_m: [0.03, 0.03], offset_m: [0.0175, 0], color: green}]
  2: [{shape: rect, size_m: [0.03, 0.03], offset_m: [0.0175, 0], color: magenta}]
