#pragma once
// YAML pattern files (config/patterns/*.yaml): a team's robot tops, read into
// sb::RobotPattern and validated, with file:line errors.
//
//   name: soccerbench
//   robot: {size_m: 0.075, height_m: 0.075}
//   ball_diameter_m: 0.0427
//   team: {shape: rect, size_m: [0.03, 0.03], offset_m: [-0.0175, 0]}
//   ids:
//     0: [{shape: rect, size_m: [0.03, 0.03], offset_m: [0.0175, 0], color: red}]
//     1: [{shape: circle, diameter_m: 0.02, offset_m: [0.02, 0.015], color: green}, ...]
//     2: ...
//
// Rects take size_m [along x, along y] and an optional rotation_deg; circles take
// diameter_m. Offsets are in the robot frame (x ahead, y left), metres.

#include <string>

#include "common/pattern.h"
#include "io/yaml_util.h"

namespace sb::io {

/// Reads and validates a pattern file; throws ConfigError naming file, line and key
/// (or the two ids that cannot be told apart).
RobotPattern LoadPattern(const std::string& path);
/// Reads a parsed pattern document; `path` names it in messages.
RobotPattern ParsePattern(const YAML::Node& root, const std::string& path);

/// The YAML text of a pattern (LoadPattern reads it back equal).
std::string PatternToYaml(const RobotPattern& pattern);

}  // namespace sb::io
