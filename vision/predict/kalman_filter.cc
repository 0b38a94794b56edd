#include "vision/predict/kalman_filter.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace sb::predict {
namespace {

using Matrix4 = KalmanBallFilter::Matrix4;

// White-noise-acceleration (piecewise constant) process noise over dt for accel variance q.
Matrix4 ProcessNoise(double dt, double q) {
  const double q11 = q * dt * dt * dt * dt / 4.0, q12 = q * dt * dt * dt / 2.0, q22 = q * dt * dt;
  Matrix4 m = Matrix4::Zero();
  for (int i = 0; i < 2; ++i) {
    m(i, i) = q11;
    m(i, i + 2) = q12;
    m(i + 2, i) = q12;
    m(i + 2, i + 2) = q22;
  }
  return m;
}

}  // namespace

KalmanBallFilter::KalmanBallFilter(const PredictorConfig& config) : config_(config) {
  config_.Validate();
}

void KalmanBallFilter::Reset() {
  const PredictorConfig c = config_;
  *this = KalmanBallFilter(c);
}

void KalmanBallFilter::Initialize(Vec2 z, double time_s) {
  initialized_ = true;
  x_ << z.x, z.y, 0.0, 0.0;
  const double sm2 = config_.meas_sigma_m * config_.meas_sigma_m;
  double sv2 = config_.init_speed_sigma_mps * config_.init_speed_sigma_mps;
  // After a jump, two consistent rejected frames give the velocity straight away.
  if (last_reject_ && time_s > last_reject_time_ && Norm(z - *last_reject_) <= config_.gate_m) {
    const double dt = time_s - last_reject_time_;
    x_(2) = (z.x - last_reject_->x) / dt;
    x_(3) = (z.y - last_reject_->y) / dt;
    sv2 = 2.0 * sm2 / (dt * dt);
  }
  p_ = Matrix4::Zero();
  p_.diagonal() << sm2, sm2, sv2, sv2;
  t_last_ = time_s;
  consecutive_rejects_ = 0;
  coast_ = 0;
  last_reject_.reset();
}

void KalmanBallFilter::Predict(double dt) {
  if (!(dt > 0.0)) return;
  const BallState now{{x_(0), x_(1)}, {x_(2), x_(3)}};
  const RollResult roll = RollBallDetailed(now, dt, config_.field, config_.ball);
  // Jacobian: constant velocity, then the bounces' reflection on position and velocity.
  Matrix4 f = Matrix4::Identity();
  f(0, 2) = dt;
  f(1, 3) = dt;
  Matrix4 j = f;
  if (roll.bounces > 0) {
    Matrix4 b = Matrix4::Zero();
    b.topLeftCorner<2, 2>() = roll.velocity_map;
    b.bottomRightCorner<2, 2>() = roll.velocity_map;
    j = b * f;
  }
  const double qa = config_.accel_sigma_mps2 * config_.accel_sigma_mps2;
  p_ = j * p_ * j.transpose() + ProcessNoise(dt, qa);
  // The mean follows the rolling model: deceleration opposite to the velocity (the
  // known input, clamped at rest) and wall reflections.
  x_ << roll.state.pos.x, roll.state.pos.y, roll.state.vel.x, roll.state.vel.y;
}

void KalmanBallFilter::Update(std::optional<Vec2> measurement, double time_s) {
  const Admission admit = AdmitUpdate(measurement, time_s, initialized_, t_last_, &stats_);
  if (admit == Admission::kIgnore) return;
  if (admit == Admission::kInitialize) {
    Initialize(*measurement, time_s);
    return;
  }
  const bool have = admit == Admission::kFuse;
  const double dt = time_s - t_last_;
  const Vector4 x_before = x_;
  const Matrix4 p_before = p_;
  Predict(dt);
  t_last_ = time_s;
  if (!have) {  // predict only
    ++coast_;
    ++stats_.coasted;
    return;
  }

  const Vec2 z = *measurement;
  const Eigen::Vector2d y(z.x - x_(0), z.y - x_(1));
  const double sm2 = config_.meas_sigma_m * config_.meas_sigma_m;
  const Eigen::Matrix2d r = sm2 * Eigen::Matrix2d::Identity();
  Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + r;
  last_d2_ = y.dot(s.ldlt().solve(y));
  const double dist = y.norm();
  if (last_d2_ > config_.gate_chi2 && dist > config_.gate_m) {
    ++stats_.outliers;
    if (++consecutive_rejects_ >= config_.reinit_after) {
      ++stats_.reinits;
      Initialize(z, time_s);
      return;
    }
    last_reject_ = z;
    last_reject_time_ = time_s;
    ++coast_;
    ++stats_.coasted;
    return;
  }
  consecutive_rejects_ = 0;
  coast_ = 0;
  last_reject_.reset();
  if (last_d2_ > config_.maneuver_chi2 && dt > 0.0) {
    // A kick (or a bounce off a robot) between frames: add an acceleration impulse
    // big enough to explain the innovation, so the velocity catches up in one frame.
    const double qk = y.squaredNorm() / (dt * dt * dt * dt);
    p_ += ProcessNoise(dt, qk);
    s = p_.topLeftCorner<2, 2>() + r;
  }
  // K = P Hᵀ S⁻¹ with H = [I 0]; Joseph form keeps P symmetric positive definite.
  const Eigen::Matrix<double, 4, 2> k = p_.leftCols<2>() * s.inverse();
  x_ += k * y;
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, 0) = 1.0;
  h(1, 1) = 1.0;
  const Matrix4 ikh = Matrix4::Identity() - k * h;
  p_ = ikh * p_ * ikh.transpose() + k * r * k.transpose();
  p_ = 0.5 * (p_ + p_.transpose());
  ++stats_.accepted;
  if (!x_.allFinite() || !p_.allFinite()) {
    // Numerical failure (should not happen): never let NaN out, restart here.
    x_ = x_before;
    p_ = p_before;
    Initialize(z, time_s);
  }
}

BallState KalmanBallFilter::Estimate() const {
  if (!initialized_) return {};
  return {{x_(0), x_(1)}, {x_(2), x_(3)}};
}

BallState KalmanBallFilter::PredictAt(double time_s) const {
  if (!initialized_) return {};
  return RollEstimate(Estimate(), t_last_, time_s, config_);
}

double KalmanBallFilter::TimeToReach(Vec2 point, double radius_m) const {
  if (!initialized_) return std::numeric_limits<double>::infinity();
  return EstimateTimeToReach(Estimate(), point, radius_m, config_);
}

}  // namespace sb::predict
