# Colour classes: HSV thresholds in OpenCV's 8-bit ranges (h 0..180, s and v
# 0..255). The hue interval wraps through 180 when its first value is larger.
# These are the built-in defaults (vision/colors.cc), tuned to the renderer's
# default palette (RGB): ball orange 255,120,0 (h 14), yellow 255,230,0 (h 27),
# blue 0,60,255 (h 113), red 230,0,0 (h 0), green 0,200,0 (h 60), magenta
# 230,0,230 (h 150), cyan 0,220,220 (h 90), and three pale colours told from
# the saturated ones by saturation: pink 255,150,200 (h 166, s 105), sky_blue
# 130,200,255 (h 103, s 125), light_green 140,255,140 (h 60, s 115).
# Saturation floors keep pixels mixed with the white lines out; the ball's low
# value floor keeps its shaded limb in.
#
# "ball", "yellow" and "blue" must exist; add any class by name (at most 31),
# as one box or a list of boxes (their union). Earlier classes win where boxes
# overlap. For a real camera, learn them from samples with `soccerbench colors`
# or copy this file, adjust it, and pass it with `--colors`.
ball: {h: [7, 20], s: [170, 255], v: [25, 255]}
yellow: {h: [21, 40], s: [150, 255], v: [60, 255]}
blue: {h: [100, 130], s: [150, 255], v: [60, 255]}
red: {h: [172, 4], s: [150, 255], v: [60, 255]}
green: {h: [45, 80], s: [150, 255], v: [50, 255]}
magenta: {h: [138, 165], s: [150, 255], v: [60, 255]}
cyan: {h: [82, 98], s: [150, 255], v: [60, 255]}
pink: {h: [156, 177], s: [55, 142], v: [80, 255]}
sky_blue: {h: [94, 114], s: [55, 142], v: [80, 255]}
light_green: {h: [45, 80], s: [55, 142], v: [80, 255]}
