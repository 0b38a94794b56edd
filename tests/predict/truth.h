#pragma once
// Analytic ball trajectories for the predictor tests, written independently of
// RollBall: closed-form rolling with constant deceleration, and one bounce off
// the top side wall solved by hand (quadratic for the contact time).

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/rng.h"
#include "common/types.h"
#include "common/world_state.h"

namespace sb::predict::testing {

/// Closed-form straight roll: p = p0 + u(v0·t - a·t²/2) until v0/a, then rest.
inline BallState StraightRoll(Vec2 p0, Vec2 v0, double a, double t) {
  const double s = Norm(v0);
  if (s == 0.0) return {p0, {0, 0}};
  const Vec2 u = (1.0 / s) * v0;
  const double ts = a > 0.0 ? s / a : 1e300;
  const double tt = std::min(t, ts);
  const double l = s * tt - 0.5 * a * tt * tt;
  return {p0 + l * u, (s - a * tt) * u};
}

/// A roll from p0 at v0 (vy > 0) that meets the wall y = wall_y once (restitution e on
/// vy), then rolls on; no other wall is reached in the test's time span.
inline BallState OneBounce(Vec2 p0, Vec2 v0, double a, double e, double wall_y, double t) {
  const double s = Norm(v0);
  const Vec2 u = (1.0 / s) * v0;
  const double l_hit = (wall_y - p0.y) / u.y;  // arc length to the contact
  // s·t - a·t²/2 = l_hit, smaller root.
  const double t_hit = (s - std::sqrt(s * s - 2.0 * a * l_hit)) / a;
  if (t <= t_hit) return StraightRoll(p0, v0, a, t);
  const BallState at = StraightRoll(p0, v0, a, t_hit);
  const Vec2 v_after{at.vel.x, -e * at.vel.y};
  return StraightRoll(at.pos, v_after, a, t - t_hit);
}

/// Noisy samples of a trajectory: z_k = truth(k·T) + σ·N(0, 1) per axis.
template <class Truth>
std::vector<Vec2> Measure(Truth&& truth, int frames, double period_s, double sigma_m, Rng& rng) {
  std::vector<Vec2> z;
  z.reserve(static_cast<std::size_t>(frames));
  for (int k = 0; k < frames; ++k) {
    const Vec2 p = truth(k * period_s).pos;
    const double nx = Gaussian(rng), ny = Gaussian(rng);
    z.push_back({p.x + sigma_m * nx, p.y + sigma_m * ny});
  }
  return z;
}

/// Root mean square of a list of errors.
inline double Rms(const std::vector<double>& e) {
  double s = 0.0;
  for (const double x : e) s += x * x;
  return e.empty() ? 0.0 : std::sqrt(s / static_cast<double>(e.size()));
}

/// Largest element (0 if empty).
inline double Max(const std::vector<double>& e) {
  return e.empty() ? 0.0 : *std::max_element(e.begin(), e.end());
}

/// The q-quantile (nearest rank, 0 <= q <= 1) of a list of errors (0 if empty).
inline double Quantile(std::vector<double> e, double q) {
  if (e.empty()) return 0.0;
  std::sort(e.begin(), e.end());
  return e[static_cast<std::size_t>(std::lround(q * static_cast<double>(e.size() - 1)))];
}

}  // namespace sb::predict::testing
