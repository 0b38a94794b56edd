#include "vision/predict/ball_filter.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "vision/predict/gh_filter.h"
#include "vision/predict/kalman_filter.h"

namespace sb::predict {
namespace {

void Require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("PredictorConfig.") + field + ": " + what);
}

bool Pos(double v) { return std::isfinite(v) && v > 0.0; }
bool NonNeg(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

void PredictorConfig::Validate() const {
  Require(std::isfinite(g) && g > 0.0 && g <= 1.0, "g", "must be in (0, 1]");
  // Stability triangle of the g-h filter: 0 < g, 0 < h, 2g + h < 4.
  Require(std::isfinite(h) && h > 0.0 && 2.0 * g + h < 4.0, "h", "must be > 0 with 2g + h < 4");
  Require(Pos(meas_sigma_m), "meas_sigma_m", "must be finite and > 0");
  Require(NonNeg(accel_sigma_mps2), "accel_sigma_mps2", "must be finite and >= 0");
  Require(Pos(init_speed_sigma_mps), "init_speed_sigma_mps", "must be finite and > 0");
  Require(Pos(gate_chi2), "gate_chi2", "must be finite and > 0");
  Require(Pos(maneuver_chi2), "maneuver_chi2", "must be finite and > 0");
  Require(Pos(gate_m), "gate_m", "must be finite and > 0");
  Require(reinit_after >= 1, "reinit_after", "must be >= 1");
  Require(Pos(max_horizon_s), "max_horizon_s", "must be finite and > 0");
  Require(Pos(ball.radius_m), "ball.radius_m", "must be finite and > 0");
  Require(NonNeg(ball.rolling_decel_mps2), "ball.rolling_decel_mps2", "must be finite and >= 0");
  Require(NonNeg(ball.wall_restitution) && ball.wall_restitution <= 1.0, "ball.wall_restitution",
          "must be in [0, 1]");
  Require(NonNeg(ball.stop_speed_mps), "ball.stop_speed_mps", "must be finite and >= 0");
  Require(Pos(field.length_m) && field.length_m > 2.0 * ball.radius_m, "field.length_m",
          "must be finite and wider than the ball");
  Require(Pos(field.width_m) && field.width_m > 2.0 * ball.radius_m, "field.width_m",
          "must be finite and wider than the ball");
  Require(NonNeg(field.corner_m), "field.corner_m", "must be finite and >= 0");
  Require(NonNeg(field.goal_width_m), "field.goal_width_m", "must be finite and >= 0");
  Require(NonNeg(field.goal_depth_m), "field.goal_depth_m", "must be finite and >= 0");
}

std::unique_ptr<BallPredictor> MakeBallPredictor(PredictorKind kind,
                                                 const PredictorConfig& config) {
  switch (kind) {
    case PredictorKind::kGh:
      return std::make_unique<GhBallFilter>(config);
    case PredictorKind::kKalman:
      return std::make_unique<KalmanBallFilter>(config);
  }
  throw std::invalid_argument("MakeBallPredictor: unknown predictor kind");
}

std::vector<Vec2> Forecast(const BallPredictor& predictor, double t0_s, double dt_s, int n) {
  std::vector<Vec2> out;
  if (n <= 0) return out;
  out.reserve(static_cast<std::size_t>(n));
  for (int k = 1; k <= n; ++k) out.push_back(predictor.PredictAt(t0_s + k * dt_s).pos);
  return out;
}

Admission AdmitUpdate(const std::optional<Vec2>& measurement, double time_s, bool initialized,
                      double last_time_s, PredictorStats* stats) {
  ++stats->updates;
  if (!std::isfinite(time_s) || (initialized && time_s < last_time_s)) {
    ++stats->bad_time;
    return Admission::kIgnore;
  }
  const bool have = measurement.has_value() && Finite(*measurement);
  if (measurement && !have) ++stats->nan_rejected;
  if (!measurement) ++stats->missed;
  if (!initialized) {
    if (!have) return Admission::kIgnore;
    ++stats->accepted;
    return Admission::kInitialize;
  }
  return have ? Admission::kFuse : Admission::kPredictOnly;
}

BallState RollEstimate(const BallState& estimate, double last_time_s, double time_s,
                       const PredictorConfig& config) {
  if (!std::isfinite(time_s) || time_s <= last_time_s) return estimate;
  return RollBall(estimate, time_s - last_time_s, config.field, config.ball);
}

double EstimateTimeToReach(const BallState& estimate, Vec2 point, double radius_m,
                           const PredictorConfig& config) {
  if (!Finite(point) || !std::isfinite(radius_m)) return std::numeric_limits<double>::infinity();
  return TimeToReachRolling(estimate, point, radius_m, config.field, config.ball,
                            config.max_horizon_s);
}

}  // namespace sb::predict
