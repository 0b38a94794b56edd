#include "match/metrics.h"

#include <cmath>

namespace sb::match {

ShotCounter::ShotCounter(const FieldGeometry& f, const BallParams& b)
    : ShotCounter(f, b, Params{}) {}

ShotCounter::ShotCounter(const FieldGeometry& f, const BallParams& b, const Params& p)
    : field_(f), ball_(b), p_(p) {}

void ShotCounter::OnFrame(const WorldState& w, double time_s) {
  // Nearest active robot to the ball.
  int nearest = -1;
  double best = 1e9;
  for (int i = 0; i < kNumRobots; ++i) {
    if (!w.robots[i].active) continue;
    const double d = Norm(Vec2{w.robots[i].pose.x, w.robots[i].pose.y} - w.ball.pos);
    if (d < best) best = d, nearest = i;
  }
  if (nearest >= 0 && best <= p_.possession_reach_m) {
    ++teams_[static_cast<int>(RobotAt(nearest).team)].possession_frames;
  }
  if (last_ && nearest >= 0 && best <= p_.touch_reach_m) {
    // A touch: the ball's velocity changed by more than rolling friction explains
    // (friction changes the speed by ~0.01 m/s per frame: far below the threshold).
    const double s0 = Norm(last_->vel);
    const Vec2 dv = w.ball.vel - last_->vel;
    if (Norm(dv) >= p_.touch_dv_mps || (s0 < 0.05 && Norm(w.ball.vel) >= p_.touch_dv_mps)) {
      CountShot(RobotAt(nearest).team, w, time_s);
    }
  }
  last_ = w.ball;
}

void ShotCounter::CountShot(TeamColor team, const WorldState& w, double time_s) {
  TeamCounters& c = teams_[static_cast<int>(team)];
  if (time_s - c.last_shot_s < p_.debounce_s) return;
  const Vec2 v = w.ball.vel, x = w.ball.pos;
  const double speed = Norm(v);
  if (speed < p_.min_shot_speed_mps) return;
  const double a = AttackSign(w, team);
  if (v.x * a <= 0.05) return;
  // Straight decelerating roll (no bounces): does it reach the goal line, and where?
  const double line_x = a * field_.HalfLength();
  const double dx = line_x - x.x;
  const double path = std::fabs(dx) * speed / std::fabs(v.x);
  const double roll = speed * speed / (2.0 * std::max(1e-6, ball_.rolling_decel_mps2));
  if (path > roll) return;
  const double y_cross = x.y + v.y * dx / v.x;
  if (std::fabs(y_cross) > field_.HalfGoal() + p_.wide_margin_m) return;
  ++c.shots;
  c.last_shot_s = time_s;
  if (!c.first_shot_s) c.first_shot_s = time_s;
  if (std::fabs(y_cross) <= field_.HalfGoal() - ball_.radius_m) {
    ++c.shots_on_target;
    c.on_target_since_restart = true;
  }
}

void ShotCounter::OnGoal(TeamColor team, double time_s) {
  TeamCounters& c = teams_[static_cast<int>(team)];
  if (!c.on_target_since_restart) {
    // Deflections, bounces and own goals: the goal still counts as a shot on target.
    ++c.shots;
    ++c.shots_on_target;
    if (!c.first_shot_s) c.first_shot_s = time_s;
  }
  OnRestart();
}

void ShotCounter::OnRestart() {
  for (auto& t : teams_) t.on_target_since_restart = false;
  last_.reset();
}

double ShotCounter::Possession(TeamColor t) const {
  const int total = teams_[0].possession_frames + teams_[1].possession_frames;
  return total == 0 ? 0.0
                    : static_cast<double>(teams_[static_cast<int>(t)].possession_frames) / total;
}

}  // namespace sb::match
