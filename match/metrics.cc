#include "match/metrics.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/angle.h"

namespace sb::match {
namespace {

// The active robot nearest the ball and its centre distance (-1 when none is active).
std::pair<int, double> NearestRobot(const WorldState& w) {
  int nearest = -1;
  double best = 1e9;
  for (int i = 0; i < kNumRobots; ++i) {
    if (!w.robots[i].active) continue;
    const double d = Norm(Vec2{w.robots[i].pose.x, w.robots[i].pose.y} - w.ball.pos);
    if (d < best) best = d, nearest = i;
  }
  return {nearest, best};
}

}  // namespace

std::optional<int> TouchDetector::OnFrame(const WorldState& w) {
  std::optional<int> out;
  if (last_ && Norm(w.ball.vel - last_->vel) >= p_.dv_mps) {
    const auto [nearest, dist] = NearestRobot(w);
    if (nearest >= 0 && dist <= p_.reach_m) out = nearest;
  }
  last_ = w.ball;
  return out;
}

ShotCounter::ShotCounter(const FieldGeometry& f, const BallParams& b)
    : ShotCounter(f, b, Params{}) {}

ShotCounter::ShotCounter(const FieldGeometry& f, const BallParams& b, const Params& p)
    : field_(f), ball_(b), p_(p), touch_(p.touch) {}

void ShotCounter::OnFrame(const WorldState& w, double time_s) {
  // Possession: the nearest active robot, if near enough.
  const auto [nearest, dist] = NearestRobot(w);
  if (nearest >= 0 && dist <= p_.possession_reach_m) {
    ++teams_[static_cast<int>(RobotAt(nearest).team)].possession_frames;
  }
  if (const std::optional<int> who = touch_.OnFrame(w)) CountShot(RobotAt(*who).team, w, time_s);
}

void ShotCounter::CountShot(TeamColor team, const WorldState& w, double time_s) {
  TeamCounters& c = teams_[static_cast<int>(team)];
  if (time_s - c.last_shot_s < p_.debounce_s) return;
  const Vec2 v = w.ball.vel, x = w.ball.pos;
  const double a = AttackSign(w, team);
  if (v.x * a < p_.min_shot_speed_mps) return;  // not heading for the opponent's line
  ++c.shots;
  c.last_shot_s = time_s;
  if (!c.first_shot_s) c.first_shot_s = time_s;
  // On target: the straight decelerating roll reaches the line inside the mouth.
  const double speed = Norm(v);
  const double dx = a * field_.HalfLength() - x.x;
  const double path = std::fabs(dx) * speed / std::fabs(v.x);
  const double roll = speed * speed / (2.0 * std::max(1e-6, ball_.rolling_decel_mps2));
  const double y_cross = x.y + v.y * dx / v.x;
  if (path <= roll && std::fabs(y_cross) <= field_.HalfGoal() - ball_.radius_m) {
    ++c.shots_on_target;
  }
}

void ShotCounter::OnRestart() { touch_.Reset(); }

double ShotCounter::Possession(TeamColor t) const {
  const int total = teams_[0].possession_frames + teams_[1].possession_frames;
  return total == 0 ? 0.0
                    : static_cast<double>(teams_[static_cast<int>(t)].possession_frames) / total;
}

double RobotPenetration(const Pose2& a, const Pose2& b, double size_m) {
  // Separating axes of two squares: each square's two edge normals.
  const double h = 0.5 * size_m;
  const Vec2 d{b.x - a.x, b.y - a.y};
  double depth = 1e9;
  for (const double th : {a.theta, a.theta + 0.5 * kPi, b.theta, b.theta + 0.5 * kPi}) {
    const Vec2 n{std::cos(th), std::sin(th)};
    // Half extent of a square of heading phi along n.
    auto extent = [&](double phi) {
      return h * (std::fabs(std::cos(phi - th)) + std::fabs(std::sin(phi - th)));
    };
    const double overlap = extent(a.theta) + extent(b.theta) - std::fabs(Dot(d, n));
    depth = std::min(depth, overlap);
  }
  return depth;
}

}  // namespace sb::match
