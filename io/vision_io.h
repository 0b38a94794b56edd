#pragma once
// YAML files of the vision module: calibration point pairs, fitted
// calibrations and colour-class thresholds. Strict: unknown keys and bad
// values are ConfigErrors naming the file, line and key.

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

#include "common/field.h"
#include "io/yaml_util.h"
#include "vision/calibration.h"
#include "vision/color_learning.h"
#include "vision/colors.h"

namespace sb::io {

/// Contents of a points file: `points: [{u, v, x, y[, z]}, ...]` (pixels, metres)
/// and optionally `image_size: [w, h]`. An entry may name a landmark instead of its
/// world point: `{name: goal_post_top_left, u, v}` (common/landmarks.h).
struct PointFile {
  std::vector<vision::PointPair> points;  ///< correspondences
  std::optional<cv::Size> image_size;     ///< when the file gives one
};

/// Reads a points file, landmark names resolved on `field`; throws ConfigError
/// (an unknown name is refused naming the close ones).
PointFile LoadPointFile(const std::string& path, const FieldGeometry& field = {});
/// Reads a parsed points document; `path` names it in messages.
PointFile ParsePointFile(const YAML::Node& root, const std::string& path,
                         const FieldGeometry& field = {});

/// Writes a points file atomically.
void SavePointFile(const std::string& path, const PointFile& file);

/// Reads a calibration written by SaveCalibration; throws ConfigError naming
/// the file (and the field when the parameters are inconsistent).
vision::Calibration LoadCalibration(const std::string& path);
/// Reads a parsed calibration document; `path` names it in messages.
vision::Calibration ParseCalibration(const YAML::Node& root, const std::string& path);

/// The YAML text of a calibration (model, image size, residual, coefficients).
std::string CalibrationToYaml(const vision::Calibration& calib);

/// Writes a calibration atomically.
void SaveCalibration(const std::string& path, const vision::Calibration& calib);

/// Reads colour classes (`ball: {h: [lo, hi], s: [lo, hi], v: [lo, hi]}`, ...;
/// absent classes and channels keep their defaults); throws ConfigError.
vision::ColorClasses LoadColorClasses(const std::string& path);
/// Reads a parsed colour-class document; `path` names it in messages.
vision::ColorClasses ParseColorClassesFile(const YAML::Node& root, const std::string& path);

/// Colour classes from an already parsed mapping (for embedding in other configs).
vision::ColorClasses ParseColorClasses(StrictMap& map);

/// Reads labelled sample pixels for `soccerbench colors`: per class name a list of
/// points [u, v] and rectangles {rect: [x, y, w, h]} (pixels); throws ConfigError
/// naming file, line and class.
std::vector<vision::ClassSamples> LoadColorSamples(const std::string& path);

/// The YAML text of a set of colour classes.
std::string ColorClassesToYaml(const vision::ColorClasses& classes);

}  // namespace sb::io
