#pragma once
// YAML reader of the camera configuration (sb::camera::CameraConfig).
// Keys mirror the struct: model.*, imperfections.*, palette.* (RGB triples; any
// key other than the scene's paints the colour class of that name). field /
// robot / ball are not read here: they come from the simulation config so camera
// and physics agree; the robot-top patterns come from pattern files (pattern_io.h).

#include <string>

#include "io/yaml_util.h"
#include "sim/camera/config.h"

namespace sb::io {

/// Reads the camera keys of `map` into *config (absent keys keep their value),
/// rejects unknown keys (ConfigError "file:line: key: unknown key") and bad
/// values (ConfigError naming the key), then validates the result.
void ReadCameraConfig(StrictMap& map, camera::CameraConfig* config);

/// Loads a camera YAML file over `base` (defaults unless given).
camera::CameraConfig LoadCameraConfig(const std::string& path,
                                      const camera::CameraConfig& base = camera::CameraConfig{});

}  // namespace sb::io
