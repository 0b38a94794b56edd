#pragma once
// Named field landmarks (IEEE VSSS pitch): world points a person can click in a
// real camera frame, by name, so a calibration points file needs no coordinates.
// Names read "<feature>_<top|bottom>_<left|right>": top is +y, right is +x.

#include <string>
#include <string_view>
#include <vector>

#include "common/field.h"
#include "common/types.h"

namespace sb {

/// One named world point of the pitch.
struct NamedLandmark {
  std::string name;  ///< e.g. "goal_post_top_left"
  Vec3 point;        ///< metres, z above the floor
  /// Part of the renderer's calibration targets (camera::LandmarkPoints); the others
  /// (field corners, marks the renderer does not paint) are for real frames only.
  bool calibration_target = true;
};

/// Every named landmark of `field`: first the calibration targets in the renderer's
/// order, then field corners, free-ball marks and penalty marks.
std::vector<NamedLandmark> FieldLandmarks(const FieldGeometry& field);

/// The landmark called `name`, or nullptr.
const NamedLandmark* FindLandmark(const std::vector<NamedLandmark>& table, std::string_view name);

/// Up to `max` names of `table` closest to `name` (ranked
/// by edit distance), for "did you mean" messages.
std::vector<std::string> CloseLandmarkNames(const std::vector<NamedLandmark>& table,
                                            std::string_view name, int max = 3);

}  // namespace sb
