# Colour classes: HSV thresholds in OpenCV's 8-bit ranges (h 0..180, s and v
# 0..255). The hue interval wraps through 180 when its first value is larger.
# These are the built-in defaults (vision/colors.h), tuned to DESIGN.md's
# palette: ball orange RGB 255,120,0 (h 14), yellow 255,230,0 (h 27), blue
# 0,60,255 (h 113), red 230,0,0 (h 0), green 0,200,0 (h 60), magenta
# 230,0,230 (h 150). Saturation floors keep pixels mixed with the white lines
# out; the ball's low value floor keeps its shaded limb in. For a real camera,
# copy this file, adjust, and pass it with `soccerbench detect --colors`.
ball: {h: [7, 20], s: [170, 255], v: [25, 255]}
yellow: {h: [21, 40], s: [150, 255], v: [60, 255]}
blue: {h: [100, 130], s: [150, 255], v: [60, 255]}
red: {h: [172, 4], s: [150, 255], v: [60, 255]}
green: {h: [45, 80], s: [150, 255], v: [50, 255]}
magenta: {h: [138, 165], s: [150, 255], v: [60, 255]}
