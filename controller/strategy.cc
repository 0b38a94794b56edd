#include "controller/strategy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/angle.h"

namespace sb::controller {
namespace {

Vec2 Unit(Vec2 v) {
  const double n = Norm(v);
  return n > 1e-12 ? (1.0 / n) * v : Vec2{1.0, 0.0};
}
Vec2 Perp(Vec2 v) { return {-v.y, v.x}; }
double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
Vec2 Pos(const Pose2& p) { return {p.x, p.y}; }
double Heading(Vec2 v) { return std::atan2(v.y, v.x); }

// Keeps a target where the robot centre can be (field minus half a body and a margin).
Vec2 ClampToField(Vec2 p, const FieldGeometry& f, double margin) {
  return {std::clamp(p.x, -f.HalfLength() + margin, f.HalfLength() - margin),
          std::clamp(p.y, -f.HalfWidth() + margin, f.HalfWidth() - margin)};
}

WheelCommand Saturate(WheelCommand w, double max_mps) {
  const double m = std::max(std::abs(w.left_mps), std::abs(w.right_mps));
  if (m > max_mps && m > 0.0) {
    const double s = max_mps / m;
    w.left_mps *= s;
    w.right_mps *= s;
  }
  return w;
}

// Straight drive along `heading` at `speed` with a proportional heading correction
// (dash and clear pushes: both controllers share it, so only the approach differs).
WheelCommand DriveAlong(const Pose2& robot, double heading, double speed, double max_mps) {
  const double e_deg = RadToDeg(WrapAngle(heading - robot.theta));
  const double k = 0.01;  // m/s per degree of heading error
  return Saturate({speed - k * e_deg, speed + k * e_deg}, max_mps);
}

int Index(const Observation& obs, int id) { return RobotIndex({obs.team, id}); }

void Require(bool ok, const char* field, const char* why) {
  if (!ok) throw std::invalid_argument(std::string("StrategyConfig.") + field + ": " + why);
}

}  // namespace

const char* PhaseName(Phase p) {
  switch (p) {
    case Phase::kIdle:
      return "idle";
    case Phase::kApproach:
      return "approach";
    case Phase::kAlign:
      return "align";
    case Phase::kDash:
      return "dash";
    case Phase::kGoalkeep:
      return "goalkeep";
    case Phase::kClear:
      return "clear";
    case Phase::kSupport:
      return "support";
    case Phase::kAvoid:
      return "avoid";
  }
  return "unknown";
}

void StrategyConfig::Validate() const {
  const double vals[] = {
      behind_ball_m,     align_enter_m,         align_exit_m,      dash_angle_deg,
      dash_lateral_m,    dash_duration_s,       dash_speed_mps,    dash_cooldown_s,
      around_ball_m,     approach_speed_mps,    aim_margin_m,      goalie_line_m,
      clear_speed_mps,   attacker_hysteresis_m, support_back_m,    avoid_radius_m,
      avoid_gain,        avoid_lookahead_m,     contest_radius_m,  stuck_time_s,
      stuck_move_m,      stuck_turn_deg,        stuck_command_mps, backoff_s,
      backoff_speed_mps, max_wheel_speed_mps};
  for (double v : vals) Require(std::isfinite(v) && v >= 0.0, "value", "must be finite and >= 0");
  Require(align_exit_m >= align_enter_m, "align_exit_m", "must be >= align_enter_m");
  Require(approach_speed_mps > 0.0, "approach_speed_mps", "must be > 0");
  Require(max_wheel_speed_mps > 0.0, "max_wheel_speed_mps", "must be > 0");
}

Vec2 ChooseAimPoint(const Observation& obs, const StrategyConfig& c) {
  const FieldGeometry& f = obs.field;
  const Vec2 goal{obs.attack_sign * f.HalfLength(), 0.0};
  // Their goalkeeper: the tracked opponent nearest their goal centre (step 5).
  const TeamColor them = Opponent(obs.team);
  double best = std::numeric_limits<double>::infinity();
  const RobotEstimate* keeper = nullptr;
  for (int id = 0; id < kRobotsPerTeam; ++id) {
    const RobotEstimate& r = obs.robots[RobotIndex({them, id})];
    if (!r.valid) continue;
    const double d = Norm(Pos(r.pose) - goal);
    if (d < best) {
      best = d;
      keeper = &r;
    }
  }
  const double a = std::max(0.0, f.HalfGoal() - c.aim_margin_m);
  // Only a robot guarding the mouth matters; otherwise shoot at the centre.
  if (keeper == nullptr || best > f.goal_area_depth_m + 0.25) return goal;
  return {goal.x, keeper->pose.y >= 0.0 ? -a : a};
}

double PredictedCrossingY(const Observation& obs, double line_x) {
  const Vec2 b = obs.ball.pos;
  const double side = line_x - b.x;  // the ball must travel this far in x
  if (std::abs(side) < 1e-9) return b.y;
  Vec2 prev = b;
  for (const Vec2& p : obs.ball_forecast) {
    if ((p.x - line_x) * (prev.x - line_x) <= 0.0 && std::abs(p.x - prev.x) > 1e-12) {
      const double f = (line_x - prev.x) / (p.x - prev.x);
      return prev.y + f * (p.y - prev.y);
    }
    prev = p;
  }
  if (obs.ball.vel.x * side > 1e-6) {  // coming towards the line: straight extrapolation
    return b.y + obs.ball.vel.y * side / obs.ball.vel.x;
  }
  return b.y;
}

TeamStrategy::TeamStrategy(const StrategyConfig& config,
                           std::shared_ptr<const MotionController> motion)
    : config_(config), motion_(std::move(motion)) {
  config_.Validate();
  if (!motion_) throw std::invalid_argument("TeamStrategy: motion controller is null");
}

std::array<WheelCommand, kRobotsPerTeam> TeamStrategy::Update(const Observation& obs,
                                                              TeamState* state) const {
  if (state == nullptr) throw std::invalid_argument("TeamStrategy::Update: state is null");
  const StrategyConfig& c = config_;
  const FieldGeometry& f = obs.field;
  const double half = 0.5 * c.robot.size_m;
  const double field_margin = half + 0.005;
  const double t = obs.time_s;
  const Vec2 own_goal{-obs.attack_sign * f.HalfLength(), 0.0};
  const Vec2 in_dir{static_cast<double>(obs.attack_sign), 0.0};  // out of our goal
  std::array<WheelCommand, kRobotsPerTeam> out{};
  std::array<bool, kRobotsPerTeam> avoid{};   // potential-field detour for this robot
  std::array<bool, kRobotsPerTeam> direct{};  // out[] already holds a direct command

  const bool ball_ok = obs.ball.valid;
  const Vec2 ball = obs.ball.pos;
  const Vec2 aim = ChooseAimPoint(obs, c);

  // ---- role assignment: attacker = field robot best placed to the ball, with hysteresis.
  auto attack_cost = [&](int id) {
    const RobotEstimate& r = obs.robots[Index(obs, id)];
    if (!r.valid || !ball_ok) return std::numeric_limits<double>::infinity();
    const Vec2 u = Unit(aim - ball);
    const Vec2 rel = Pos(r.pose) - ball;
    double cost = Norm(rel - (-c.behind_ball_m) * u);
    if (Dot(rel, u) > 0.0) cost += c.around_ball_m;  // on the wrong side: must go round
    return cost;
  };
  {
    const double c1 = attack_cost(1), c2 = attack_cost(2);
    int a = state->attacker;
    if (a != 1 && a != 2) a = c1 <= c2 ? 1 : 2;
    const double mine = a == 1 ? c1 : c2, other = a == 1 ? c2 : c1;
    if (other < mine - c.attacker_hysteresis_m || !std::isfinite(mine)) a = 3 - a;
    state->attacker = a;
  }
  const int attacker = state->attacker;
  const int support = 3 - attacker;

  // ---- goalkeeper (id 0): on its line inside the goal area, tracks the crossing point.
  {
    const int id = 0;
    RobotIntent& in = state->intents[id];
    const RobotEstimate& r = obs.robots[Index(obs, id)];
    const double line_x = own_goal.x + obs.attack_sign * c.goalie_line_m;
    const double area_x_far = own_goal.x + obs.attack_sign * f.goal_area_depth_m;
    const double ymax = 0.5 * f.goal_area_width_m - half;
    const double x_lo = std::min(line_x, area_x_far), x_hi = std::max(line_x, area_x_far);
    if (r.valid) {
      const bool in_area = ball_ok && std::abs(ball.x - own_goal.x) < f.goal_area_depth_m + 0.02 &&
                           std::abs(ball.y) < 0.5 * f.goal_area_width_m + 0.02;
      if (in_area && Norm(obs.ball.vel) < c.clear_speed_mps) {
        // Clear: push the ball away from our goal, approaching from the goal side.
        const Vec2 u = Unit(ball - own_goal + Vec2{0.3 * obs.attack_sign, 0.0});
        const Vec2 rel = Pos(r.pose) - ball;
        Vec2 p = Dot(rel, u) < -0.02 ? ball + 0.08 * u : ball - c.behind_ball_m * u;
        p = {std::clamp(p.x, x_lo, x_hi), std::clamp(p.y, -ymax, ymax)};
        in.phase = Phase::kClear;
        in.target = {p.x, p.y, Heading(u)};
        in.aim = ball + 0.3 * u;
      } else {
        const double y = ball_ok ? PredictedCrossingY(obs, line_x) : 0.0;
        const double ylim = std::min(ymax, f.HalfGoal() + 0.02);
        // Face along the line (+-90 deg, whichever is nearer): moves along it are then
        // straight forward or backward.
        const double th =
            std::abs(WrapAngle(r.pose.theta - kPi / 2)) <= kPi / 2 ? kPi / 2 : -kPi / 2;
        in.phase = Phase::kGoalkeep;
        in.target = {line_x, std::clamp(y, -ylim, ylim), th};
        in.aim = {line_x, y};
      }
    } else {
      in.phase = Phase::kIdle;
    }
    state->memory[id].skill = in.phase;
  }

  // ---- attacker: the shooting skill, steps 1-7.
  {
    const int id = attacker;
    RobotIntent& in = state->intents[id];
    RobotMemory& m = state->memory[id];
    const RobotEstimate& r = obs.robots[Index(obs, id)];
    if (!r.valid || !ball_ok) {
      in.phase = Phase::kIdle;
      m.skill = Phase::kIdle;
    } else {
      const Vec2 rp = Pos(r.pose);
      // Steps 2-4: interception. Earliest forecast point whose shooting point the robot can
      // reach in time (distance at a nominal speed, plus a heading-change allowance).
      Vec2 b = ball;
      const std::size_t n = obs.ball_forecast.size();
      for (std::size_t k = 0; k <= n; ++k) {
        const double tk = static_cast<double>(k) * obs.forecast_dt_s;
        const Vec2 bk = k == 0 ? ball : obs.ball_forecast[k - 1];
        const Vec2 pk = bk - c.behind_ball_m * Unit(aim - bk);
        const double reach = Norm(pk - rp) / c.approach_speed_mps;
        b = bk;
        if (reach <= tk || k == n) break;
      }
      const Vec2 u = Unit(aim - b);  // shooting direction
      const Vec2 shoot_point = ClampToField(b - c.behind_ball_m * u, f, field_margin);
      const Vec2 rel = rp - b;
      const double along = Dot(rel, u);  // < 0: behind the ball
      const double lateral = std::abs(Cross(u, rel));
      const double dist_sp = Norm(shoot_point - rp);
      const double head_err = std::abs(RadToDeg(WrapAngle(Heading(u) - r.pose.theta)));

      if (m.skill == Phase::kDash && t >= m.dash_until_s) {
        m.skill = Phase::kApproach;  // step 7 done: re-plan
        m.cooldown_until_s = t + c.dash_cooldown_s;
      }
      if (m.skill != Phase::kDash) {
        if (m.skill != Phase::kAlign && m.skill != Phase::kApproach) m.skill = Phase::kApproach;
        if (m.skill == Phase::kApproach && dist_sp < c.align_enter_m) m.skill = Phase::kAlign;
        if (m.skill == Phase::kAlign && dist_sp > c.align_exit_m) m.skill = Phase::kApproach;
        const bool ready = along < -0.5 * c.behind_ball_m && lateral < c.dash_lateral_m &&
                           head_err < c.dash_angle_deg && -along < c.behind_ball_m + 0.06 &&
                           t >= m.cooldown_until_s;
        if (ready && (m.skill == Phase::kAlign || m.skill == Phase::kApproach)) {
          m.skill = Phase::kDash;  // step 7: dash through the ball
          m.dash_until_s = t + c.dash_duration_s;
          m.dash_aim = aim;
        }
      }
      in.aim = m.skill == Phase::kDash ? m.dash_aim : aim;
      if (m.skill == Phase::kDash) {
        const double th = Heading(m.dash_aim - rp);
        in.phase = Phase::kDash;
        in.target = {m.dash_aim.x, m.dash_aim.y, th};
        out[id] = DriveAlong(r.pose, th, c.dash_speed_mps, c.max_wheel_speed_mps);
        direct[id] = true;
      } else {
        in.phase = m.skill;
        Vec2 p = shoot_point;
        if (along > -0.5 * c.behind_ball_m && lateral < c.around_ball_m) {
          // On the wrong side of the ball: go round it on the side we are on (never push
          // the ball back towards our own goal).
          const double s = Cross(u, rel) >= 0.0 ? 1.0 : -1.0;
          p = ClampToField(b + (s * c.around_ball_m) * Perp(u) - (0.5 * c.behind_ball_m) * u, f,
                           field_margin);
          in.phase = Phase::kApproach;
          m.skill = Phase::kApproach;
        }
        // Step 6: the target heading is the shooting direction.
        in.target = {p.x, p.y, Heading(u)};
        avoid[id] = in.phase == Phase::kApproach;
      }
    }
  }

  // ---- support/defender: covers between ball and our goal, off the attacker's line.
  {
    const int id = support;
    RobotIntent& in = state->intents[id];
    const RobotEstimate& r = obs.robots[Index(obs, id)];
    if (!r.valid) {
      in.phase = Phase::kIdle;
    } else {
      const Vec2 bpos = ball_ok ? ball : Vec2{0.0, 0.0};
      Vec2 p;
      if (Dot(bpos - own_goal, in_dir) < 0.5 * f.length_m) {
        // Ball in our half: cover on the goal-ball line, support_back_m goal-side of the ball
        // but outside our goal area.
        const Vec2 g2b = bpos - own_goal;
        const double d = std::max(f.goal_area_depth_m + 0.08, Norm(g2b) - c.support_back_m);
        p = own_goal + d * Unit(g2b);
      } else {
        // Ball in their half: wait for rebounds behind the ball on the far side.
        p = {bpos.x - obs.attack_sign * c.support_back_m, bpos.y > 0 ? -0.25 : 0.25};
      }
      // Stay out of the attacker's way: push off the attacker-ball corridor.
      const RobotEstimate& ar = obs.robots[Index(obs, attacker)];
      if (ar.valid && ball_ok) {
        const Vec2 a = Pos(ar.pose);
        const Vec2 ab = bpos - a;
        const double len = Norm(ab);
        if (len > 1e-6) {
          const double s = std::clamp(Dot(p - a, ab) / (len * len), 0.0, 1.0);
          const Vec2 closest = a + s * ab;
          const double clear = 0.15;
          if (Norm(p - closest) < clear) {
            const double side = Cross(ab, p - a) >= 0.0 ? 1.0 : -1.0;
            p = closest + (side * clear) * Perp(Unit(ab));
          }
        }
      }
      p = ClampToField(p, f, field_margin);
      in.phase = Phase::kSupport;
      in.target = {p.x, p.y, Heading(bpos - p)};
      in.aim = bpos;
      avoid[id] = true;
    }
    state->memory[id].skill = in.phase;
  }

  // ---- motion: potential-field detour, stuck back-off, then the motion controller.
  for (int id = 0; id < kRobotsPerTeam; ++id) {
    RobotIntent& in = state->intents[id];
    RobotMemory& m = state->memory[id];
    const RobotEstimate& r = obs.robots[Index(obs, id)];
    if (!r.valid || in.phase == Phase::kIdle) {
      out[id] = {};
      m.last_command = {};
      m.stuck_since_s = -1.0;
      continue;
    }
    const Vec2 rp = Pos(r.pose);
    // Stuck: commanding for stuck_time_s while moving/turning less than the thresholds.
    if (t < m.backoff_until_s) {
      const double s = (m.last_command.left_mps + m.last_command.right_mps) >= 0.0 ? -1.0 : 1.0;
      out[id] = {s * c.backoff_speed_mps, s * c.backoff_speed_mps};
      in.phase = Phase::kAvoid;
      continue;  // keep last_command: the back-off direction stays fixed
    }
    const bool commanding = std::max(std::abs(m.last_command.left_mps),
                                     std::abs(m.last_command.right_mps)) > c.stuck_command_mps;
    if (!commanding || m.stuck_since_s < 0.0 || Norm(rp - m.stuck_anchor) > c.stuck_move_m ||
        std::abs(RadToDeg(WrapAngle(r.pose.theta - m.stuck_anchor_theta))) > c.stuck_turn_deg) {
      m.stuck_anchor = rp;
      m.stuck_anchor_theta = r.pose.theta;
      m.stuck_since_s = commanding ? t : -1.0;
    } else if (t - m.stuck_since_s >= c.stuck_time_s) {
      m.backoff_until_s = t + c.backoff_s;
      m.stuck_since_s = -1.0;
      const double s = (m.last_command.left_mps + m.last_command.right_mps) >= 0.0 ? -1.0 : 1.0;
      out[id] = {s * c.backoff_speed_mps, s * c.backoff_speed_mps};
      in.phase = Phase::kAvoid;
      continue;
    }
    if (!direct[id]) {
      Pose2 goal = in.target;
      if (avoid[id]) {
        // Potential field (Khatib): attraction to the target, repulsion (1/d - 1/d0) from
        // every other tracked robot within avoid_radius_m that is nearer than the target.
        const Vec2 to_t = Vec2{goal.x, goal.y} - rp;
        const double dt = Norm(to_t);
        Vec2 force = Unit(to_t);
        bool active = false;
        for (int j = 0; j < kNumRobots; ++j) {
          if (j == Index(obs, id) || !obs.robots[j].valid) continue;
          const Vec2 away = rp - Pos(obs.robots[j].pose);
          const double d = Norm(away);
          if (d >= c.avoid_radius_m || d >= dt || d < 1e-6) continue;
          // Robots contesting the ball are not obstacles for the attacker: it must get there.
          if (id == attacker && ball_ok &&
              Norm(Pos(obs.robots[j].pose) - ball) < c.contest_radius_m) {
            continue;
          }
          const double mag = c.avoid_gain * (1.0 / d - 1.0 / c.avoid_radius_m) * 0.1;
          // Radial push plus an equal sideways one, so a robot dead ahead is passed on the
          // side it is not on (a purely radial field only brakes head-on).
          const double side = Cross(to_t, Pos(obs.robots[j].pose) - rp) > 0.0 ? -1.0 : 1.0;
          force = force + mag * Unit(away) + (side * mag) * Perp(Unit(to_t));
          active = true;
        }
        if (active && Norm(force - Unit(to_t)) > 0.05) {
          const Vec2 sub = rp + std::min(dt, c.avoid_lookahead_m) * Unit(force);
          const Vec2 s = ClampToField(sub, f, field_margin);
          goal = {s.x, s.y, Heading(force)};
          in.phase = Phase::kAvoid;
          in.target = goal;
        }
      }
      out[id] = motion_->Drive(r.pose, goal);
    }
    m.last_command = out[id];
  }
  return out;
}

}  // namespace sb::controller
