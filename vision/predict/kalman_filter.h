#pragma once
// Constant-velocity Kalman filter on (x, y, vx, vy): white-noise-acceleration
// process noise, the rolling deceleration as a known input (via RollBall, so
// it never reverses the ball), wall bounces in the predict step, a Mahalanobis
// outlier gate with re-initialisation after consecutive rejections, and an
// inflation of the covariance when an accepted innovation says "kick".

#include <Eigen/Core>
#include <optional>
#include <string>

#include "vision/predict/ball_filter.h"

namespace sb::predict {

/// The Kalman ball filter.
class KalmanBallFilter final : public BallPredictor {
 public:
  /// State vector (x, y, vx, vy).
  using Vector4 = Eigen::Matrix<double, 4, 1>;
  /// 4 × 4 covariance.
  using Matrix4 = Eigen::Matrix<double, 4, 4>;

  /// Validates the config (std::invalid_argument).
  explicit KalmanBallFilter(const PredictorConfig& config);

  void Update(std::optional<Vec2> measurement, double time_s) override;
  BallState Estimate() const override;
  BallState PredictAt(double time_s) const override;
  double TimeToReach(Vec2 point, double radius_m) const override;
  void Reset() override;
  bool initialized() const override { return initialized_; }
  double last_time() const override { return t_last_; }
  PredictorStats stats() const override { return stats_; }
  int coast_frames() const override { return coast_; }
  PredictorKind kind() const override { return PredictorKind::kKalman; }

  /// State covariance at the last update.
  const Matrix4& covariance() const { return p_; }
  /// Mahalanobis² of the last measurement offered (accepted or not).
  double last_mahalanobis2() const { return last_d2_; }
  /// The config in use.
  const PredictorConfig& config() const { return config_; }

 private:
  void Initialize(Vec2 z, double time_s);
  void Predict(double dt_s);

  PredictorConfig config_;
  bool initialized_ = false;
  Vector4 x_ = Vector4::Zero();
  Matrix4 p_ = Matrix4::Identity();
  double t_last_ = 0.0;
  double last_d2_ = 0.0;
  int consecutive_rejects_ = 0;
  int coast_ = 0;  // updates since the last fused measurement
  std::optional<Vec2> last_reject_;
  double last_reject_time_ = 0.0;
  PredictorStats stats_;
};

}  // namespace sb::predict
