#pragma once
// Pitch and body dimensions (IEEE VSSS 3 v 3 defaults). Constant model data,
// shared by the simulator, the renderer and the controllers.

#include <array>

#include "common/types.h"

namespace sb {

/// The pitch. Origin at the centre spot, +x towards the right-hand goal.
struct FieldGeometry {
  double length_m = 1.50;                ///< goal line to goal line
  double width_m = 1.30;                 ///< side wall to side wall
  double wall_height_m = 0.05;           ///< height of the border walls
  double wall_thickness_m = 0.025;       ///< drawn/collision thickness outside the field
  double corner_m = 0.07;                ///< legs of the 45° corner triangles
  double goal_width_m = 0.40;            ///< inside width of each goal mouth
  double goal_depth_m = 0.10;            ///< depth of each goal behind its line
  double goal_area_width_m = 0.70;       ///< along y
  double goal_area_depth_m = 0.15;       ///< along x, from the goal line
  double center_circle_radius_m = 0.20;  ///< centre circle
  double line_width_m = 0.005;           ///< painted line width (renderer)

  /// x of the right goal line (the left one is at -HalfLength()).
  double HalfLength() const { return 0.5 * length_m; }
  /// y of the top side wall (the bottom one is at -HalfWidth()).
  double HalfWidth() const { return 0.5 * width_m; }
  /// Half the goal mouth width.
  double HalfGoal() const { return 0.5 * goal_width_m; }

  /// VSSS free-ball marks: (±0.375, ±0.40).
  std::array<Vec2, 4> FreeBallMarks() const {
    const double fx = 0.25 * length_m, fy = 0.40;
    return {{{-fx, -fy}, {-fx, fy}, {fx, -fy}, {fx, fy}}};
  }
};

/// Differential-drive robot, constant parameters (defaults: docs/paper-notes.md, conventions).
struct RobotParams {
  double size_m = 0.075;                 ///< side of the cube
  double mass_kg = 0.18;                 ///< total mass
  double wheel_track_m = 0.065;          ///< distance between the wheel contacts
  double wheel_radius_m = 0.025;         ///< wheel radius
  double max_wheel_speed_mps = 1.2;      ///< top ground speed of a wheel
  double motor_time_constant_s = 0.030;  ///< first-order motor lag
  double wheel_friction = 0.8;           ///< mu between wheel and carpet
  double body_friction = 0.3;            ///< mu between robot body and other bodies
  double restitution = 0.3;              ///< robot-robot bounce
};

/// The ball (orange golf ball).
struct BallParams {
  double radius_m = 0.02135;        ///< 42.7 mm diameter
  double mass_kg = 0.046;           ///< 46 g
  double rolling_decel_mps2 = 0.3;  ///< constant (Coulomb) rolling deceleration
  double wall_restitution = 0.6;    ///< bounce off the walls
  double robot_restitution = 0.5;   ///< bounce off robots
  double stop_speed_mps = 0.005;    ///< below this the rolling model clamps to rest
};

}  // namespace sb
