#pragma once
// The paper's predictor: a g-h (alpha-beta) filter per axis, eqs. (5)-(6) read
// as in docs/paper-notes.md: predict x̄ = x̂ + T·v̂, innovation r = z - x̄,
// x̂ = x̄ + g·r, v̂ = v̂ + h·r/T, with T the actual time since the last update.

#include <optional>
#include <string>

#include "vision/predict/ball_filter.h"

namespace sb::predict {

/// A pair of g-h gains.
struct GhGains {
  double g = 0.0;  ///< position gain
  double h = 0.0;  ///< velocity gain
};

/// Expanding-memory (least-squares line fit) gains for measurement n (n = 0 is the
/// first): g = 2(2n+1)/((n+2)(n+1)), h = 6/((n+2)(n+1)). n = 1 gives (1, 1): the
/// two-point velocity.
GhGains ExpandingMemoryGains(int n);

/// Critically damped (fading-memory) pair for a given g: θ = √(1-g), h = (1-θ)².
GhGains CriticallyDampedGains(double g);

/// One axis of the filter.
struct GhAxis {
  double x = 0.0;  ///< position estimate x̂
  double v = 0.0;  ///< velocity estimate v̂
};

/// One textbook step of eqs. (5)-(6) on one axis: z measured dt_s after the estimate s.
GhAxis GhStep(const GhAxis& s, double z, double dt_s, GhGains gains);

/// The g-h ball filter (both axes) with start-up gains, a distance gate, missing frames.
class GhBallFilter final : public BallPredictor {
 public:
  /// Validates the config (std::invalid_argument).
  explicit GhBallFilter(const PredictorConfig& config);

  void Update(std::optional<Vec2> measurement, double time_s) override;
  BallState Estimate() const override;
  BallState PredictAt(double time_s) const override;
  double TimeToReach(Vec2 point, double radius_m) const override;
  void Reset() override;
  bool initialized() const override { return initialized_; }
  double last_time() const override { return t_last_; }
  PredictorStats stats() const override { return stats_; }
  int coast_frames() const override { return coast_; }
  PredictorKind kind() const override { return PredictorKind::kGh; }

  /// The gains the next accepted measurement would use.
  GhGains NextGains() const;
  /// The config in use.
  const PredictorConfig& config() const { return config_; }

 private:
  void Initialize(Vec2 z, double time_s);
  BallState PredictState(double dt_s) const;  // the recursion's own predict step

  PredictorConfig config_;
  bool initialized_ = false;
  GhAxis ax_, ay_;
  double t_last_ = 0.0;
  int n_ = 0;  // measurements in the fit so far (start-up gains index)
  int consecutive_rejects_ = 0;
  int coast_ = 0;  // updates since the last fused measurement
  std::optional<Vec2> last_reject_;
  double last_reject_time_ = 0.0;
  PredictorStats stats_;
};

}  // namespace sb::predict
