#pragma once
// The paper's kinematic model, eq. (1): an ideal differential-drive robot (no lag, no
// slip) closed around a MotionController with the paper's sample-and-hold period. The
// reference plant of the controller tests, benchmarks and the posture drill.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/angle.h"
#include "common/rng.h"
#include "common/types.h"
#include "controller/motion.h"

namespace sb::controller {

/// Loop settings.
struct KinematicConfig {
  double dt_s = 0.001;         ///< integration step
  double period_s = 0.035;     ///< commands held for T = 35 ms
  double max_wheel_mps = 1.2;  ///< wheel speed saturation of the plant
  double track_m = 0.065;      ///< wheel track
  double timeout_s = 10.0;     ///< give up after this
  double pos_tol_m = 0.02;     ///< posture reached: within 2 cm ...
  double ang_tol_deg = 5.0;    ///< ... and 5 degrees of the desired heading
};

/// Outcome of one run.
struct PostureRun {
  bool reached = false;           ///< posture within tolerance for settle_s before the timeout
  double time_s = 0.0;            ///< time-to-posture: start of that final stretch within tolerance
  bool position_reached = false;  ///< position within tolerance at some time
  double position_time_s = 0.0;   ///< first time the position was within tolerance
  double heading_err_at_position_deg = 0.0;  ///< |heading error| at position_time_s
  double final_dist_m = 0.0;                 ///< at the end of the run
  double final_err_deg = 0.0;                ///< at the end of the run
  double max_backward_mps = 0.0;             ///< most negative mean wheel speed seen (as positive)
};

/// One start/target pair.
struct StartTarget {
  Pose2 start;   ///< initial posture
  Pose2 target;  ///< desired posture
};

/// Wheel speeds clamped to the plant's limit (each wheel independently, as motors do).
inline double ClampWheel(double v, double m) { return std::clamp(v, -m, m); }

/// Integrates eq. (1) until the posture has stayed within tolerance for `settle_s` (a pass
/// through the tolerance does not count), or until the timeout.
inline PostureRun RunToPosture(const MotionController& c, Pose2 p, const Pose2& target,
                               const KinematicConfig& k = {}, double settle_s = 1.0) {
  PostureRun r;
  const int steps_per_period = static_cast<int>(std::lround(k.period_s / k.dt_s));
  const int max_periods = static_cast<int>(k.timeout_s / k.period_s);
  double t = 0.0;
  double inside_since = -1.0;  // start of the current stretch within tolerance
  for (int n = 0; n < max_periods && !r.reached; ++n) {
    const WheelCommand w = c.Drive(p, target);
    const double vl = ClampWheel(w.left_mps, k.max_wheel_mps);
    const double vr = ClampWheel(w.right_mps, k.max_wheel_mps);
    const double v = 0.5 * (vl + vr), om = (vr - vl) / k.track_m;
    r.max_backward_mps = std::max(r.max_backward_mps, -v);
    for (int s = 0; s < steps_per_period; ++s) {
      const double mid = p.theta + 0.5 * om * k.dt_s;
      p.x += v * std::cos(mid) * k.dt_s;
      p.y += v * std::sin(mid) * k.dt_s;
      p.theta = WrapAngle(p.theta + om * k.dt_s);
      t += k.dt_s;
      const double d = std::hypot(target.x - p.x, target.y - p.y);
      const double e = std::abs(RadToDeg(WrapAngle(target.theta - p.theta)));
      if (!r.position_reached && d < k.pos_tol_m) {
        r.position_reached = true;
        r.position_time_s = t;
        r.heading_err_at_position_deg = e;
      }
      if (d < k.pos_tol_m && e < k.ang_tol_deg) {
        if (inside_since < 0.0) inside_since = t;
        if (t - inside_since >= settle_s) {
          r.reached = true;
          r.time_s = inside_since;
          break;
        }
      } else {
        inside_since = -1.0;
      }
    }
  }
  r.final_dist_m = std::hypot(target.x - p.x, target.y - p.y);
  r.final_err_deg = std::abs(RadToDeg(WrapAngle(target.theta - p.theta)));
  return r;
}

/// n random start postures (any heading) and targets on the pitch, reproducible from seed.
inline std::vector<StartTarget> RandomStarts(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<StartTarget> out;
  out.reserve(static_cast<std::size_t>(n));
  while (static_cast<int>(out.size()) < n) {
    StartTarget s;
    s.start = {Uniform(rng, -0.70, 0.70), Uniform(rng, -0.60, 0.60), Uniform(rng, -kPi, kPi)};
    s.target = {Uniform(rng, -0.55, 0.55), Uniform(rng, -0.45, 0.45), Uniform(rng, -kPi, kPi)};
    if (std::hypot(s.start.x - s.target.x, s.start.y - s.target.y) < 0.05) continue;
    out.push_back(s);
  }
  return out;
}

}  // namespace sb::controller
