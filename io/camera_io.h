#pragma once
// The one reader of a camera description: a `camera:` block of a match config or
// scenario, and a `--camera` file (render, match, bench, serve), have the same keys
// (docs/notes/camera.md): pose and lens (width_px, height_px, position, tilt_deg,
// roll_deg, yaw_deg, fov_y_deg, k1, k2), imperfections (noise_sigma, vignetting,
// lighting_gradient, light_gain, flicker, exposure_s, drop_rate, max_blur_samples)
// and palette: {name: [r, g, b]}. field / robot / ball are not read here: they come
// from the simulation config so camera and physics agree; the robot-top patterns
// come from pattern files (pattern_io.h).

#include <string>

#include "io/yaml_util.h"
#include "match/options.h"

namespace sb::io {

/// Reads the camera keys of `map` into *o (absent keys keep their value), refuses
/// unknown keys, the old `model:` / `imperfections:` blocks (with the new form) and bad
/// values (ConfigError "file:line: key: message"), and checks the result over the
/// default camera, then calls map.Finish().
void ReadCameraOverrides(StrictMap& map, match::CameraOverrides* o);

/// Loads a `--camera` file: the keys of a `camera:` block at its top level.
match::CameraOverrides LoadCameraFile(const std::string& path);

}  // namespace sb::io
