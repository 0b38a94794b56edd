#pragma once
// Angle helpers. Radians inside; the paper's controllers work in degrees and
// convert at their boundary.

#include <numbers>

namespace sb {

/// pi, as a double.
inline constexpr double kPi = std::numbers::pi;

/// Wraps an angle to (-pi, pi].
double WrapAngle(double rad);

/// Wraps an angle in degrees to (-180, 180].
double WrapDegrees(double deg);

/// Degrees to radians.
constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }

/// Radians to degrees.
constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

}  // namespace sb
