#pragma once
// Robot pose filter: position by a g-h filter per axis, heading by a g-h
// filter on the unit vector (cos θ, sin θ): the innovation is the signed angle
// between the predicted and measured heading vectors, so it wraps correctly at
// ±π and the angular rate estimate never sees a 2π jump.

#include <optional>

#include "common/types.h"
#include "vision/predict/gh_filter.h"

namespace sb::predict {

/// Constant model of a robot pose filter.
struct RobotFilterConfig {
  double g_pos = 0.6;                      ///< position gain (robots manoeuvre more than the ball)
  double h_pos = BenedictBordnerH(0.6);    ///< velocity gain
  double g_theta = 0.6;                    ///< heading gain
  double h_theta = BenedictBordnerH(0.6);  ///< angular rate gain
  bool startup_gains = true;               ///< least-squares gains for the first frames
  double jump_reset_m = 0.30;  ///< a position jump this large re-initialises (placement)
  /// Throws std::invalid_argument naming the first bad field.
  void Validate() const;
};

/// Filters one robot's measured poses; NaN-safe (bad measurements are ignored and counted).
class RobotFilter {
 public:
  /// Explicit gains (validated, std::invalid_argument); the filter works from the
  /// measurements' own time stamps, so it needs no nominal period.
  explicit RobotFilter(const RobotFilterConfig& config = RobotFilterConfig{});

  /// Fuses a pose stamped with capture time; nullopt = not seen (predict only).
  void Update(std::optional<Pose2> measurement, double time_s);
  /// Filtered pose at the last update (theta in (-pi, pi]).
  Pose2 pose() const;
  /// World-frame velocity and angular rate.
  Twist twist() const;
  /// Constant-velocity, constant-turn-rate extrapolation to time_s (no earlier than the
  /// last update).
  Pose2 PredictAt(double time_s) const;
  /// True once a pose has been fused.
  bool initialized() const { return initialized_; }
  /// Time of the last update.
  double last_time() const { return t_last_; }
  /// Measurements ignored because of NaN/inf (pose or time).
  int nan_rejected() const { return nan_rejected_; }
  /// Forgets everything.
  void Reset();

 private:
  void Initialize(const Pose2& z, double time_s);

  RobotFilterConfig config_;
  bool initialized_ = false;
  GhAxis ax_, ay_;
  double c_ = 1.0, s_ = 0.0;  // heading unit vector
  double omega_ = 0.0;
  double t_last_ = 0.0;
  int n_ = 0;
  int nan_rejected_ = 0;
};

}  // namespace sb::predict
