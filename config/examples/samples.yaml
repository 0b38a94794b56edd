# Labelled pixels for `soccerbench colors`: per colour class, points [u, v] and
# rectangles {rect: [x, y, w, h]} (pixels) on one frame. These are on the kickoff
# frame `soccerbench render --seed 1 --time 0 --out frame.png` (640 x 480): the
# ball on the centre spot, the yellow goalkeeper's team square and red ID, the
# blue goalkeeper's team square, the ID squares of yellow 1 and yellow 2.
ball: [{rect: [316, 236, 7, 7]}]
yellow: [{rect: [73, 237, 5, 5]}]
blue: [{rect: [560, 237, 5, 5]}]
red: [{rect: [86, 237, 5, 5]}]
green: [{rect: [195, 306, 5, 5]}]
magenta: [{rect: [296, 237, 5, 5]}]
