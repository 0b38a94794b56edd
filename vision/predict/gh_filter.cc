#include "vision/predict/gh_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sb::predict {
GhGains ExpandingMemoryGains(int n) {
  const double k = std::max(0, n);
  const double den = (k + 2.0) * (k + 1.0);
  return {2.0 * (2.0 * k + 1.0) / den, 6.0 / den};
}

GhGains CriticallyDampedGains(double g) {
  const double theta = std::sqrt(std::max(0.0, 1.0 - g));
  return {g, (1.0 - theta) * (1.0 - theta)};
}

GhAxis GhStep(const GhAxis& s, double z, double dt_s, GhGains gains) {
  const double x_bar = s.x + dt_s * s.v;  // predict
  const double r = z - x_bar;             // innovation
  GhAxis out;
  out.x = x_bar + gains.g * r;                          // eq. (6)
  out.v = dt_s > 0.0 ? s.v + gains.h * r / dt_s : s.v;  // eq. (5)
  return out;
}

GhBallFilter::GhBallFilter(const PredictorConfig& config) : config_(config) { config_.Validate(); }

void GhBallFilter::Reset() {
  const PredictorConfig c = config_;
  *this = GhBallFilter(c);
}

GhGains GhBallFilter::NextGains() const {
  const GhGains ss{config_.g, config_.h};
  if (!config_.startup_gains) return ss;
  const GhGains em = ExpandingMemoryGains(n_);
  return {std::max(em.g, ss.g), std::max(em.h, ss.h)};
}

void GhBallFilter::Initialize(Vec2 z, double time_s) {
  initialized_ = true;
  ax_ = {z.x, 0.0};
  ay_ = {z.y, 0.0};
  n_ = 1;
  // After a jump, two consistent rejected frames give the velocity straight away.
  if (last_reject_ && time_s > last_reject_time_ && Norm(z - *last_reject_) <= config_.gate_m) {
    const double dt = time_s - last_reject_time_;
    ax_.v = (z.x - last_reject_->x) / dt;
    ay_.v = (z.y - last_reject_->y) / dt;
    n_ = 2;
  }
  t_last_ = time_s;
  consecutive_rejects_ = 0;
  coast_ = 0;
  last_reject_.reset();
}

BallState GhBallFilter::PredictState(double dt_s) const {
  const BallState now{{ax_.x, ay_.x}, {ax_.v, ay_.v}};
  if (config_.gh_rolling_model) return RollBall(now, dt_s, config_.field, config_.ball);
  return {{ax_.x + dt_s * ax_.v, ay_.x + dt_s * ay_.v}, now.vel};
}

void GhBallFilter::Update(std::optional<Vec2> measurement, double time_s) {
  const Admission admit = AdmitUpdate(measurement, time_s, initialized_, t_last_, &stats_);
  if (admit == Admission::kIgnore) return;
  if (admit == Admission::kInitialize) {
    Initialize(*measurement, time_s);
    return;
  }
  const bool have = admit == Admission::kFuse;
  const double dt = time_s - t_last_;
  const BallState pred = PredictState(dt);
  if (!have) {  // predict only
    ++coast_;
    ++stats_.coasted;
    ax_ = {pred.pos.x, pred.vel.x};
    ay_ = {pred.pos.y, pred.vel.y};
    t_last_ = time_s;
    return;
  }
  const Vec2 z = *measurement;
  if (Norm(z - pred.pos) > config_.gate_m) {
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
    ax_ = {pred.pos.x, pred.vel.x};
    ay_ = {pred.pos.y, pred.vel.y};
    t_last_ = time_s;
    return;
  }
  consecutive_rejects_ = 0;
  coast_ = 0;
  last_reject_.reset();
  const GhGains gains = NextGains();
  // The step on the predicted state (textbook: the same as GhStep on the estimate).
  const GhAxis px{pred.pos.x, pred.vel.x}, py{pred.pos.y, pred.vel.y};
  const double rx = z.x - px.x, ry = z.y - py.x;
  ax_.x = px.x + gains.g * rx;
  ay_.x = py.x + gains.g * ry;
  if (dt > 0.0) {
    ax_.v = px.v + gains.h * rx / dt;
    ay_.v = py.v + gains.h * ry / dt;
  }
  ++n_;
  ++stats_.accepted;
  t_last_ = time_s;
}

BallState GhBallFilter::Estimate() const {
  if (!initialized_) return {};
  return {{ax_.x, ay_.x}, {ax_.v, ay_.v}};
}

BallState GhBallFilter::PredictAt(double time_s) const {
  if (!initialized_) return {};
  return RollEstimate(Estimate(), t_last_, time_s, config_);
}

double GhBallFilter::TimeToReach(Vec2 point, double radius_m) const {
  if (!initialized_) return std::numeric_limits<double>::infinity();
  return EstimateTimeToReach(Estimate(), point, radius_m, config_);
}

}  // namespace sb::predict
