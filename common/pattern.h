#pragma once
// A team's robot-top pattern as plain data: robot and ball size, the team
// shape (drawn in the team's colour) and, per robot id, the ID shapes with
// their colour-class names. The same pattern drives the renderer (what a
// synthetic frame shows) and the vision (what a robot looks like), so any
// team's layout can be rendered and checked against truth. Geometry is in the
// robot frame: x ahead (the heading), y to the left, metres.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "common/types.h"

namespace sb {

/// Outline of one coloured shape.
enum class ShapeKind : std::uint8_t { kRect, kCircle };

/// One coloured shape on the robot top.
struct PatternShape {
  ShapeKind kind = ShapeKind::kRect;  ///< rectangle or circle
  double length_m = 0.03;             ///< rect: side along its own x; circle: diameter
  double width_m = 0.03;              ///< rect: side along its own y (circle: = length_m)
  Vec2 offset;                        ///< centre in the robot frame
  double rotation_deg = 0;            ///< rect: its x axis from the robot's x, CCW
  std::string color;                  ///< colour-class name (team shape: the team's)

  /// True when robot-frame point (lx, ly) lies inside (edges included).
  bool Contains(double lx, double ly) const;
  /// Area in m^2.
  double Area() const;
  /// Smallest extent (rect: shorter side; circle: diameter).
  double MinorExtent() const;
  /// Exact equality.
  bool operator==(const PatternShape&) const = default;
};

/// Colour-class name of the ball; a team shape's class is its TeamName().
inline constexpr const char* kBallClass = "ball";

/// A well-formed colour-class name: lowercase letters, digits and _ (not empty). The
/// vision's tables also reserve "none" for unclassified pixels.
inline bool IsColorClassName(std::string_view name) {
  return !name.empty() &&
         name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string_view::npos;
}

/// A team's robots as the camera sees them.
struct RobotPattern {
  std::string name = "soccerbench";  ///< shown in records and overlays
  double robot_size_m = 0.075;       ///< side of the square footprint
  double robot_height_m = 0.075;     ///< height of the top above the floor
  double ball_diameter_m = 0.0427;   ///< ball the vision looks for
  /// Team shape; its colour is the team's, so `color` is ignored here.
  PatternShape team{ShapeKind::kRect, 0.03, 0.03, {-0.0175, 0}, 0, ""};
  /// ID shapes per robot id (soccerbench's own: one square ahead, red / green / magenta).
  std::array<std::vector<PatternShape>, kRobotsPerTeam> ids{{
      {{ShapeKind::kRect, 0.03, 0.03, {0.0175, 0}, 0, "red"}},
      {{ShapeKind::kRect, 0.03, 0.03, {0.0175, 0}, 0, "green"}},
      {{ShapeKind::kRect, 0.03, 0.03, {0.0175, 0}, 0, "magenta"}},
  }};

  /// Throws std::invalid_argument naming the field ("ids.1[0].offset_m: ...") when a
  /// shape leaves the top, two shapes overlap, two shapes of one colour lie closer
  /// than `gap_m` (they would grow into one blob), an ID shape uses the ball or a
  /// team colour, an id's heading is ambiguous (the pattern maps onto itself under a
  /// turn), or two ids cannot be told apart ("ids 0 and 1 ..."). `tolerance_m` is
  /// how far a shape centre may move and still match (the detector's tolerance).
  void Validate(double tolerance_m = 0.008, double gap_m = 0.002) const;
  /// Exact equality.
  bool operator==(const RobotPattern&) const = default;
};

/// Every distinct ID colour name the pattern uses, in first-use order.
std::vector<std::string> IdColors(const RobotPattern& p);

/// A shape centre with its colour, relative to the team shape's centre.
struct PatternPoint {
  std::string color;  ///< colour-class name
  Vec2 rel;           ///< centre minus the team shape's centre, robot frame
};

/// Rotation (rad) about the team shape's centre that maps every point of `a` onto a
/// distinct point of `b` of the same colour within `tolerance_m`, trying each
/// candidate turn; with `skip_identity`, matchings that pair every point with
/// itself are ignored (for a pattern against itself). False when none exists.
bool MatchUnderRotation(const std::vector<PatternPoint>& a, const std::vector<PatternPoint>& b,
                        double tolerance_m, bool skip_identity, double* turn_rad);

/// The ID points of robot `id` relative to the team shape.
std::vector<PatternPoint> IdPoints(const RobotPattern& p, int id);

}  // namespace sb
