# An example of a team's own robot tops (the README's `ours.yaml`): a team-colour
# circle in the centre and two small ID squares at the front corners. Offsets are
# in the robot frame (x ahead, y to the left), metres; the vision takes the
# heading from the team patch towards the ID patches. The renderer paints it and
# the vision reads it, so `render --pattern` then `detect --pattern` is checked
# against the ground truth. Other layouts: config/patterns/*.yaml.
name: ours
robot: {size_m: 0.075, height_m: 0.075}
ball_diameter_m: 0.0427
team: {shape: circle, diameter_m: 0.032, offset_m: [-0.008, 0]}
ids:
  0:
    - {shape: rect, size_m: [0.02, 0.02], offset_m: [0.022, 0.018], color: red}
    - {shape: rect, size_m: [0.02, 0.02], offset_m: [0.022, -0.018], color: red}
  1:
    - {shape: rect, size_m: [0.02, 0.02], offset_m: [0.022, 0.018], color: green}
    - {shape: rect, size_m: [0.02, 0.02], offset_m: [0.022, -0.018], color: red}
  2:
    - {shape: rect, size_m: [0.02, 0.02], offset_m: [0.022, 0.018], color: red}
    - {shape: rect, size_m: [0.02, 0.02], offset_m: [0.022, -0.018], color: green}
