#pragma once
// Plain value types shared by every module. SI units throughout.

#include <cmath>
#include <cstdint>

#include "common/choice.h"

namespace sb {

/// A 2-D vector in metres (or m/s); deliberately tiny so states stay plain data.
struct Vec2 {
  double x = 0.0;  ///< x component
  double y = 0.0;  ///< y component
  /// Exact equality, component by component.
  bool operator==(const Vec2&) const = default;
};

/// Sum of two vectors.
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
/// Difference of two vectors.
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
/// Vector scaled by s.
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
/// Dot product.
inline double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// Euclidean norm.
inline double Norm(Vec2 a) { return std::hypot(a.x, a.y); }

/// A 3-D point in metres (world frame, z up from the floor).
struct Vec3 {
  double x = 0.0;  ///< x component
  double y = 0.0;  ///< y component
  double z = 0.0;  ///< z component, height above the floor
  /// Exact equality.
  bool operator==(const Vec3&) const = default;
};

/// Planar pose: position of the robot centre and heading from +x, CCW.
struct Pose2 {
  double x = 0.0;      ///< metres
  double y = 0.0;      ///< metres
  double theta = 0.0;  ///< radians, in (-pi, pi]
  /// Exact equality.
  bool operator==(const Pose2&) const = default;
};

/// Planar velocity in the world frame.
struct Twist {
  double vx = 0.0;     ///< m/s
  double vy = 0.0;     ///< m/s
  double omega = 0.0;  ///< rad/s, CCW
  /// Exact equality.
  bool operator==(const Twist&) const = default;
};

/// Left and right wheel ground speeds of a differential-drive robot (m/s).
struct WheelCommand {
  double left_mps = 0.0;   ///< left wheel, m/s, + drives forward
  double right_mps = 0.0;  ///< right wheel, m/s, + drives forward
  /// Exact equality.
  bool operator==(const WheelCommand&) const = default;
};

/// The two teams, by the colour of their team patch.
enum class TeamColor : std::uint8_t { kYellow = 0, kBlue = 1 };

/// The other team.
constexpr TeamColor Opponent(TeamColor t) {
  return t == TeamColor::kYellow ? TeamColor::kBlue : TeamColor::kYellow;
}

/// Lowercase name, "yellow" or "blue".
constexpr const char* TeamName(TeamColor t) { return t == TeamColor::kYellow ? "yellow" : "blue"; }

/// Robots per team (VSSS 3 v 3).
inline constexpr int kRobotsPerTeam = 3;
/// Robots on the pitch.
inline constexpr int kNumRobots = 2 * kRobotsPerTeam;

/// A robot's identity: its team and its id (0, 1, 2) inside the team.
struct RobotId {
  TeamColor team = TeamColor::kYellow;  ///< team colour
  int id = 0;                           ///< 0 .. kRobotsPerTeam-1
  /// Exact equality.
  bool operator==(const RobotId&) const = default;
};

/// Index of a robot in WorldState::robots: yellow 0..2, then blue 3..5.
constexpr int RobotIndex(RobotId r) { return static_cast<int>(r.team) * kRobotsPerTeam + r.id; }

/// Inverse of RobotIndex.
constexpr RobotId RobotAt(int index) {
  return {index < kRobotsPerTeam ? TeamColor::kYellow : TeamColor::kBlue, index % kRobotsPerTeam};
}

}  // namespace sb

/// Names of the team colours ("yellow", "blue").
template <>
struct sb::ChoiceTable<sb::TeamColor> {
  static constexpr std::array<std::pair<TeamColor, const char*>, 2> kNames{
      {{TeamColor::kYellow, "yellow"}, {TeamColor::kBlue, "blue"}}};
};
