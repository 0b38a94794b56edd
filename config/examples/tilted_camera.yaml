# A camera mounted off-centre and tilted, with barrel distortion: the case a real
# team's camera is in (docs/notes/calibrate_real_frame.md). The keys of a camera:
# block (docs/notes/camera.md): `render/match/bench --camera` this file, or paste it
# under `camera:` in a match config.
position: [0.05, -0.35, 2.0]  # metres: 35 cm towards the bottom wall
tilt_deg: 10                  # looks back towards +y, at the pitch centre
roll_deg: 1.5
fov_y_deg: 42
k1: -0.08
k2: 0.01
