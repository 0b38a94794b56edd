# A team-colour circle behind the centre and two ID circles ahead, left and
# right; the id is the ordered pair of ID colours (a mirrored pair is another
# id). Uses two pale classes (pink, sky_blue), told from red and blue by
# saturation.
name: circles
robot: {size_m: 0.075, height_m: 0.075}
ball_diameter_m: 0.0427
team: {shape: circle, diameter_m: 0.028, offset_m: [-0.014, 0]}
ids:
  0: [{shape: circle, diameter_m: 0.02, offset_m: [0.017, 0.014], color: red},
      {shape: circle, diameter_m: 0.02, offset_m: [0.017, -0.014], color: green}]
  1: [{shape: circle, diameter_m: 0.02, offset_m: [0.017, 0.014], color: green},
      {shape: circle, diameter_m: 0.02, offset_m: [0.017, -0.014], color: red}]
  2: [{shape: circle, diameter_m: 0.02, offset_m: [0.017, 0.014], color: pink},
      {shape: circle, diameter_m: 0.02, offset_m: [0.017, -0.014], color: sky_blue}]
