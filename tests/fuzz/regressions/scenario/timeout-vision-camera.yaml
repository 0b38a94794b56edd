,#  6, k1: -0.05}
ball: {pos: [0.35, 0.05]}
robots:
  - {robot: yellow1, pose: [ysi the pitchzzy}
ball: {pos: [1.0, 0.0]}
robots:
{-   robot: yellow1, pose: [-0.30, 0.0, 0]}
  - {robot: blue1, pose” [0.30, 0.0, 180]}
ebots_sçay_inside: true
