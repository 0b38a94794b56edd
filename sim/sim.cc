#include "sim/sim.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/angle.h"

namespace sb::sim {
namespace {

// Box2D length units per metre. Box2D's tolerances (linear slop 0.005, polygon
// skin 0.01) are tuned for metre-sized bodies; our robots are 7.5 cm and the
// ball 2 cm, so we simulate in centimetres: skin 0.1 mm, slop 0.05 mm.
constexpr double kScale = 100.0;
constexpr float kDt = static_cast<float>(kTickSeconds);

// Fixture tags (b2FixtureUserData::pointer) used to pick contact materials.
constexpr std::uintptr_t kTagWall = 1;
constexpr std::uintptr_t kTagRobot = 2;
constexpr std::uintptr_t kTagBall = 3;

b2Vec2 ToB2(double x, double y) {
  return {static_cast<float>(x * kScale), static_cast<float>(y * kScale)};
}

// WrapAngle for angles already within a few turns (Box2D's is kept below 4 pi):
// a cheaper, equally deterministic alternative to std::remainder.
double WrapSmallAngle(double a) {
  constexpr double kTwoPi = 2.0 * kPi;
  while (a > kPi) a -= kTwoPi;
  while (a <= -kPi) a += kTwoPi;
  return a;
}

std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void RequireFinite(double v, const std::string& name) {
  if (std::isnan(v)) throw std::invalid_argument(name + " is NaN");
  if (std::isinf(v)) throw std::invalid_argument(name + " is infinite");
}

void RequirePositive(double v, const std::string& name) {
  RequireFinite(v, name);
  if (!(v > 0.0)) throw std::invalid_argument(name + " must be > 0 (got " + Num(v) + ")");
}

void RequireNonNegative(double v, const std::string& name) {
  RequireFinite(v, name);
  if (v < 0.0) throw std::invalid_argument(name + " must be >= 0 (got " + Num(v) + ")");
}

void RequireUnit(double v, const std::string& name) {
  RequireFinite(v, name);
  if (v < 0.0 || v > 1.0) {
    throw std::invalid_argument(name + " must be in [0, 1] (got " + Num(v) + ")");
  }
}

std::string RobotName(int i) {
  const RobotId id = RobotAt(i);
  return std::string(TeamName(id.team)) + " " + std::to_string(id.id);
}

// Sets per-pair restitution when a contact starts (Box2D's default mix is the
// maximum of the two fixtures, which cannot express ball-wall != robot-wall).
class Materials : public b2ContactListener {
 public:
  Materials(const RobotParams& robot, const BallParams& ball) : robot_(robot), ball_(ball) {}

  void BeginContact(b2Contact* contact) override {
    const std::uintptr_t a = contact->GetFixtureA()->GetUserData().pointer;
    const std::uintptr_t b = contact->GetFixtureB()->GetUserData().pointer;
    const bool has_ball = a == kTagBall || b == kTagBall;
    const bool has_wall = a == kTagWall || b == kTagWall;
    double e = robot_.restitution;  // robot-robot and robot-wall
    if (has_ball) e = has_wall ? ball_.wall_restitution : ball_.robot_restitution;
    contact->SetRestitution(static_cast<float>(e));
    // Slow bounces must still bounce (Box2D's default threshold is 1 m/s).
    contact->SetRestitutionThreshold(static_cast<float>(0.01 * kScale));
  }

 private:
  RobotParams robot_;
  BallParams ball_;
};

// The boundary of the playable area, counter-clockwise: field with corner
// triangles cut off, plus each goal's inside.
std::array<Vec2, 16> PitchOutline(const FieldGeometry& f) {
  const double hl = f.HalfLength(), hw = f.HalfWidth(), c = f.corner_m, g = f.HalfGoal(),
               d = f.goal_depth_m;
  return {{{hl, -hw + c},
           {hl, -g},
           {hl + d, -g},
           {hl + d, g},
           {hl, g},
           {hl, hw - c},
           {hl - c, hw},
           {-hl + c, hw},
           {-hl, hw - c},
           {-hl, g},
           {-hl - d, g},
           {-hl - d, -g},
           {-hl, -g},
           {-hl, -hw + c},
           {-hl + c, -hw},
           {hl - c, -hw}}};
}

double SegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = Dot(ab, ab);
  double t = len2 > 0.0 ? Dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return Norm(p - (a + t * ab));
}

}  // namespace

bool InsidePitch(const FieldGeometry& field, Vec2 p, double margin_m) {
  const std::array<Vec2, 16> poly = PitchOutline(field);
  bool inside = false;
  double dist = 1e300;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x_cross) inside = !inside;
    }
    dist = std::min(dist, SegmentDistance(p, a, b));
  }
  return inside ? dist >= margin_m : (margin_m < 0.0 && dist <= -margin_m);
}

void SimConfig::Validate() const {
  const FieldGeometry& f = field;
  RequirePositive(f.length_m, "field.length_m");
  RequirePositive(f.width_m, "field.width_m");
  RequirePositive(f.wall_height_m, "field.wall_height_m");
  RequirePositive(f.wall_thickness_m, "field.wall_thickness_m");
  RequireNonNegative(f.corner_m, "field.corner_m");
  RequirePositive(f.goal_width_m, "field.goal_width_m");
  RequirePositive(f.goal_depth_m, "field.goal_depth_m");
  RequireNonNegative(f.goal_area_width_m, "field.goal_area_width_m");
  RequireNonNegative(f.goal_area_depth_m, "field.goal_area_depth_m");
  RequireNonNegative(f.center_circle_radius_m, "field.center_circle_radius_m");
  RequireNonNegative(f.line_width_m, "field.line_width_m");
  if (f.HalfGoal() + f.corner_m > f.HalfWidth()) {
    throw std::invalid_argument("field.goal_width_m " + Num(f.goal_width_m) +
                                " leaves no room for the corner triangles");
  }
  if (f.corner_m >= f.HalfLength()) {
    throw std::invalid_argument("field.corner_m must be < half the field length");
  }
  RequirePositive(robot.size_m, "robot.size_m");
  RequirePositive(robot.mass_kg, "robot.mass_kg");
  RequirePositive(robot.wheel_track_m, "robot.wheel_track_m");
  RequirePositive(robot.wheel_radius_m, "robot.wheel_radius_m");
  RequirePositive(robot.max_wheel_speed_mps, "robot.max_wheel_speed_mps");
  RequireNonNegative(robot.motor_time_constant_s, "robot.motor_time_constant_s");
  RequireNonNegative(robot.wheel_friction, "robot.wheel_friction");
  RequireNonNegative(robot.body_friction, "robot.body_friction");
  RequireUnit(robot.restitution, "robot.restitution");
  if (robot.size_m > f.goal_width_m) {
    // Not a physical problem, but kickoff placement assumes robots are small.
    throw std::invalid_argument("robot.size_m must be <= field.goal_width_m");
  }
  RequirePositive(ball.radius_m, "ball.radius_m");
  RequirePositive(ball.mass_kg, "ball.mass_kg");
  RequireNonNegative(ball.rolling_decel_mps2, "ball.rolling_decel_mps2");
  RequireUnit(ball.wall_restitution, "ball.wall_restitution");
  RequireUnit(ball.robot_restitution, "ball.robot_restitution");
  RequireNonNegative(ball.stop_speed_mps, "ball.stop_speed_mps");
  if (2.0 * ball.radius_m >= f.goal_width_m) {
    throw std::invalid_argument("ball.radius_m is too large for the goal");
  }
  if (referee.half_ticks <= 0) {
    throw std::invalid_argument("referee.half_ticks must be > 0 (got " +
                                std::to_string(referee.half_ticks) + ")");
  }
  RequireNonNegative(referee.stuck_speed_mps, "referee.stuck_speed_mps");
  if (referee.stuck_ticks <= 0) {
    throw std::invalid_argument("referee.stuck_ticks must be > 0 (got " +
                                std::to_string(referee.stuck_ticks) + ")");
  }
  RequireNonNegative(referee.free_ball_clearance_m, "referee.free_ball_clearance_m");
  RequirePositive(gravity_mps2, "gravity_mps2");
  if (velocity_iterations < 1) throw std::invalid_argument("velocity_iterations must be >= 1");
  if (position_iterations < 1) throw std::invalid_argument("position_iterations must be >= 1");
  RequireNonNegative(continuous_above_mps, "continuous_above_mps");
}

WorldState KickoffState(const SimConfig& config, TeamColor kicking_team, bool yellow_defends_left) {
  const FieldGeometry& f = config.field;
  const double half = 0.5 * config.robot.size_m;
  WorldState s;
  s.yellow_defends_left = yellow_defends_left;
  s.first_kickoff = kicking_team;
  for (int t = 0; t < 2; ++t) {
    const TeamColor team = t == 0 ? TeamColor::kYellow : TeamColor::kBlue;
    const double own = -static_cast<double>(AttackSign(s, team));  // sign of own half
    const double heading = own < 0.0 ? 0.0 : kPi;                  // face the other goal
    const bool kicking = team == kicking_team;
    // Goalkeeper on its goal line, defender in its own half, attacker behind
    // the ball (kicking team) or outside the centre circle (the other team).
    const std::array<Vec2, kRobotsPerTeam> pos = {{
        {own * (f.HalfLength() - half - 0.02), 0.0},
        {own * 0.5 * f.HalfLength(), kicking ? -0.20 : 0.20},
        {kicking ? own * (config.ball.radius_m + half + 0.02)
                 : own * (f.center_circle_radius_m + 1.5 * half + 0.02),
         0.0},
    }};
    for (int id = 0; id < kRobotsPerTeam; ++id) {
      RobotState& r = s.robot({team, id});
      r.pose = {pos[id].x, pos[id].y, heading};
      r.active = true;
    }
  }
  return s;
}

struct Sim::Impl {
  SimConfig config;
  WorldState state;
  std::unique_ptr<b2World> world;
  Materials materials;
  std::array<b2Body*, kNumRobots> robots{};
  b2Body* ball = nullptr;
  double robot_mass = 0;     // kg, as Box2D computed it from the density
  double robot_inertia = 0;  // kg * unit^2 about the centre
  double lag_beta = 1;       // exact first-order step: 1 - exp(-dt / tau)
  std::int64_t stuck = 0;    // ticks the ball has been stuck
  Vec2 anchor;               // where the ball was when it last moved freely

  explicit Impl(const SimConfig& c) : config(c), materials(c.robot, c.ball) {
    config.Validate();
    world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    world->SetAllowSleeping(false);
    world->SetContinuousPhysics(true);
    world->SetContactListener(&materials);
    BuildWalls();
    BuildBodies();
    const double tau = config.robot.motor_time_constant_s;
    lag_beta = tau > 0.0 ? -std::expm1(-kTickSeconds / tau) : 1.0;
  }

  void AddWallBox(b2Body* body, double x0, double y0, double x1, double y1) {
    b2PolygonShape box;
    const b2Vec2 c = ToB2(0.5 * (x0 + x1), 0.5 * (y0 + y1));
    box.SetAsBox(static_cast<float>(0.5 * (x1 - x0) * kScale),
                 static_cast<float>(0.5 * (y1 - y0) * kScale), c, 0.0f);
    AddWallShape(body, box);
  }

  void AddWallShape(b2Body* body, const b2Shape& shape) {
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.friction = static_cast<float>(config.robot.body_friction);
    fd.restitution = static_cast<float>(config.ball.wall_restitution);
    fd.userData.pointer = kTagWall;
    body->CreateFixture(&fd);
  }

  // Solid boxes and triangles (two-sided, unlike chain shapes), thick enough
  // that nothing tunnels; the ball is a bullet on top of that.
  void BuildWalls() {
    const FieldGeometry& f = config.field;
    const double hl = f.HalfLength(), hw = f.HalfWidth(), t = f.wall_thickness_m, g = f.HalfGoal(),
                 d = f.goal_depth_m, c = f.corner_m;
    b2BodyDef bd;
    bd.type = b2_staticBody;
    b2Body* body = world->CreateBody(&bd);
    const double outer_x = hl + d + t;
    AddWallBox(body, -outer_x, hw, outer_x, hw + t);    // top
    AddWallBox(body, -outer_x, -hw - t, outer_x, -hw);  // bottom
    for (const double s : {-1.0, 1.0}) {
      // End walls beside the goal, from the posts to the side walls.
      AddWallBox(body, std::min(s * hl, s * (hl + d + t)), g, std::max(s * hl, s * (hl + d + t)),
                 hw);
      AddWallBox(body, std::min(s * hl, s * (hl + d + t)), -hw, std::max(s * hl, s * (hl + d + t)),
                 -g);
      // Goal back wall.
      AddWallBox(body, std::min(s * (hl + d), s * (hl + d + t)), -g,
                 std::max(s * (hl + d), s * (hl + d + t)), g);
      // Corner triangles.
      if (c > 0.0) {
        for (const double sy : {-1.0, 1.0}) {
          b2PolygonShape tri;
          const b2Vec2 v[3] = {ToB2(s * hl, sy * hw), ToB2(s * (hl - c), sy * hw),
                               ToB2(s * hl, sy * (hw - c))};
          tri.Set(v, 3);
          AddWallShape(body, tri);
        }
      }
    }
  }

  void BuildBodies() {
    const RobotParams& rp = config.robot;
    const double half = 0.5 * rp.size_m * kScale;
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(half), static_cast<float>(half));
    b2FixtureDef fd;
    fd.shape = &box;
    fd.density = static_cast<float>(rp.mass_kg / (rp.size_m * rp.size_m * kScale * kScale));
    fd.friction = static_cast<float>(rp.body_friction);
    fd.restitution = static_cast<float>(rp.restitution);
    fd.userData.pointer = kTagRobot;
    for (b2Body*& r : robots) {
      b2BodyDef bd;
      bd.type = b2_dynamicBody;
      r = world->CreateBody(&bd);
      r->CreateFixture(&fd);
    }
    robot_mass = robots[0]->GetMass();
    robot_inertia = robots[0]->GetInertia();

    const BallParams& bp = config.ball;
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(bp.radius_m * kScale);
    b2FixtureDef bfd;
    bfd.shape = &circle;
    bfd.density =
        static_cast<float>(bp.mass_kg / (kPi * bp.radius_m * bp.radius_m * kScale * kScale));
    bfd.friction = 0.0f;  // no spin-up on contact: a top-down ball has no useful spin
    bfd.restitution = static_cast<float>(bp.wall_restitution);
    bfd.userData.pointer = kTagBall;
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.bullet = true;
    bd.fixedRotation = true;
    ball = world->CreateBody(&bd);
    ball->CreateFixture(&bfd);
  }

  void Validate(const WorldState& s) const {
    if (s.tick < 0) throw std::invalid_argument("tick must be >= 0");
    if (s.half != 1 && s.half != 2) throw std::invalid_argument("half must be 1 or 2");
    if (s.score.yellow < 0 || s.score.blue < 0) {
      throw std::invalid_argument("score must be >= 0");
    }
    const double vmax = config.robot.max_wheel_speed_mps;
    for (int i = 0; i < kNumRobots; ++i) {
      const RobotState& r = s.robots[i];
      const std::string p = "robots[" + std::to_string(i) + "].";
      RequireFinite(r.pose.x, p + "pose.x");
      RequireFinite(r.pose.y, p + "pose.y");
      RequireFinite(r.pose.theta, p + "pose.theta");
      RequireFinite(r.twist.vx, p + "twist.vx");
      RequireFinite(r.twist.vy, p + "twist.vy");
      RequireFinite(r.twist.omega, p + "twist.omega");
      RequireFinite(r.wheel.left_mps, p + "wheel.left_mps");
      RequireFinite(r.wheel.right_mps, p + "wheel.right_mps");
      if (std::abs(r.wheel.left_mps) > vmax || std::abs(r.wheel.right_mps) > vmax) {
        throw std::invalid_argument(p + "wheel exceeds robot.max_wheel_speed_mps " + Num(vmax));
      }
      if (r.active && !InsidePitch(config.field, {r.pose.x, r.pose.y})) {
        throw std::invalid_argument(p + "pose (" + Num(r.pose.x) + ", " + Num(r.pose.y) +
                                    ") is outside the pitch");
      }
    }
    RequireFinite(s.ball.pos.x, "ball.pos.x");
    RequireFinite(s.ball.pos.y, "ball.pos.y");
    RequireFinite(s.ball.vel.x, "ball.vel.x");
    RequireFinite(s.ball.vel.y, "ball.vel.y");
    if (!InsidePitch(config.field, s.ball.pos)) {
      throw std::invalid_argument("ball.pos (" + Num(s.ball.pos.x) + ", " + Num(s.ball.pos.y) +
                                  ") is outside the pitch");
    }
  }

  // Puts the Box2D bodies where `s` says (s already validated).
  void Place(const WorldState& s) {
    for (int i = 0; i < kNumRobots; ++i) {
      const RobotState& r = s.robots[i];
      b2Body* b = robots[i];
      b->SetEnabled(r.active);
      b->SetTransform(ToB2(r.pose.x, r.pose.y), static_cast<float>(r.pose.theta));
      b->SetLinearVelocity(ToB2(r.twist.vx, r.twist.vy));
      b->SetAngularVelocity(static_cast<float>(r.twist.omega));
    }
    ball->SetTransform(ToB2(s.ball.pos.x, s.ball.pos.y), 0.0f);
    ball->SetLinearVelocity(ToB2(s.ball.vel.x, s.ball.vel.y));
    state = s;
    stuck = 0;
    anchor = s.ball.pos;
  }

  // Wheel traction for one robot: the wheel rim speeds follow the commands
  // with a first-order lag; each wheel's contact pushes the body towards the
  // no-slip velocity (eq. (1): v = (vl + vr) / 2, omega = (vr - vl) / L, no
  // sideways motion), with the force at each contact limited to mu * N.
  void Drive(int i, const WheelCommand& cmd) {
    RobotState& r = state.robots[i];
    const RobotParams& rp = config.robot;
    const double vmax = rp.max_wheel_speed_mps;
    const double cl = std::clamp(cmd.left_mps, -vmax, vmax);
    const double cr = std::clamp(cmd.right_mps, -vmax, vmax);
    r.wheel.left_mps += (cl - r.wheel.left_mps) * lag_beta;
    r.wheel.right_mps += (cr - r.wheel.right_mps) * lag_beta;

    b2Body* b = robots[i];
    const b2Transform& xf = b->GetTransform();
    const double fx = xf.q.c, fy = xf.q.s;  // forward unit vector; lateral (left) is (-fy, fx)
    const b2Vec2 v = b->GetLinearVelocity();
    const double omega = b->GetAngularVelocity();
    const double v_fwd = v.x * fx + v.y * fy;
    const double v_lat = -v.x * fy + v.y * fx;

    const double track = rp.wheel_track_m * kScale;
    const double want_fwd = 0.5 * (r.wheel.left_mps + r.wheel.right_mps) * kScale;
    const double want_omega = (r.wheel.right_mps - r.wheel.left_mps) / rp.wheel_track_m;
    const double inv_dt = 1.0 / kTickSeconds;
    // Forces that would reach the no-slip velocity in this tick.
    const double f_sum = robot_mass * (want_fwd - v_fwd) * inv_dt;
    const double f_diff = robot_inertia * (want_omega - omega) * inv_dt / (0.5 * track);
    const double f_lat = 0.5 * robot_mass * (-v_lat) * inv_dt;
    // Coulomb limit per wheel: the weight is shared by the two wheels.
    const double limit = rp.wheel_friction * 0.5 * robot_mass * config.gravity_mps2 * kScale;

    const double px = xf.p.x, py = xf.p.y;
    for (const double side : {+1.0, -1.0}) {  // +1 left wheel, -1 right wheel
      double f_long = 0.5 * (f_sum - side * f_diff);
      double f_side = f_lat;
      const double mag = std::sqrt(f_long * f_long + f_side * f_side);
      if (mag > limit) {  // skid: friction saturates (friction circle)
        const double k = limit / mag;
        f_long *= k;
        f_side *= k;
      }
      const b2Vec2 force(static_cast<float>(f_long * fx - f_side * fy),
                         static_cast<float>(f_long * fy + f_side * fx));
      const b2Vec2 point(static_cast<float>(px - side * 0.5 * track * fy),
                         static_cast<float>(py + side * 0.5 * track * fx));
      b->ApplyForce(force, point, true);
    }
  }

  // Constant (Coulomb) rolling deceleration, clamped at rest.
  void RollBall() {
    const b2Vec2 v = ball->GetLinearVelocity();
    const double speed = std::sqrt(static_cast<double>(v.x) * v.x + static_cast<double>(v.y) * v.y);
    if (speed == 0.0) return;
    const double next = speed - config.ball.rolling_decel_mps2 * kScale * kTickSeconds;
    if (next <= config.ball.stop_speed_mps * kScale) {
      ball->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    } else {
      const double k = next / speed;
      ball->SetLinearVelocity(b2Vec2(static_cast<float>(v.x * k), static_cast<float>(v.y * k)));
    }
  }

  void ReadBack() {
    for (int i = 0; i < kNumRobots; ++i) {
      RobotState& r = state.robots[i];
      if (!r.active) continue;
      b2Body* b = robots[i];
      const b2Vec2 p = b->GetPosition();
      const b2Vec2 v = b->GetLinearVelocity();
      const double angle = b->GetAngle();
      r.pose = {p.x / kScale, p.y / kScale, WrapSmallAngle(angle)};
      r.twist = {v.x / kScale, v.y / kScale, b->GetAngularVelocity()};
      // Keep Box2D's float angle small so it keeps its precision.
      if (std::abs(angle) > 4.0 * kPi) b->SetTransform(p, static_cast<float>(r.pose.theta));
    }
    const b2Vec2 p = ball->GetPosition();
    const b2Vec2 v = ball->GetLinearVelocity();
    state.ball = {{p.x / kScale, p.y / kScale}, {v.x / kScale, v.y / kScale}};
  }

  // Kickoff placement that keeps the clock, score, half and sides.
  void PlaceKickoff(TeamColor kicking) {
    WorldState k = KickoffState(config, kicking, state.yellow_defends_left);
    k.tick = state.tick;
    k.score = state.score;
    k.half = state.half;
    k.first_kickoff = state.first_kickoff;
    for (int i = 0; i < kNumRobots; ++i) k.robots[i].active = state.robots[i].active;
    Place(k);
  }

  // True when a robot centred at p, at any heading, is clear of the walls, the
  // corner triangles and the goals (its circumscribed circle plus 5 mm inside).
  bool FreeSpot(Vec2 p, const WorldState& s, int self, double edge) const {
    const FieldGeometry& f = config.field;
    if (std::abs(p.x) > f.HalfLength() - edge || std::abs(p.y) > f.HalfWidth() - edge) return false;
    if (!InsidePitch(f, p, edge)) return false;
    // Circumscribed circles apart: no overlap whatever the two headings.
    const double apart = config.robot.size_m * std::sqrt(2.0) + 0.005;
    for (int j = 0; j < kNumRobots; ++j) {
      const RobotState& q = s.robots[j];
      if (j == self || !q.active) continue;
      if (Norm(Vec2{q.pose.x - p.x, q.pose.y - p.y}) < apart) return false;
    }
    return true;
  }

  void PlaceFreeBall() {
    const FieldGeometry& f = config.field;
    const std::array<Vec2, 4> marks = f.FreeBallMarks();
    Vec2 mark = marks[0];
    for (const Vec2& m : marks) {
      if (Norm(m - state.ball.pos) < Norm(mark - state.ball.pos)) mark = m;
    }
    WorldState s = state;
    s.ball = {mark, {0.0, 0.0}};
    const double clear = config.referee.free_ball_clearance_m;
    const double edge = 0.5 * config.robot.size_m * std::sqrt(2.0) + 0.005;
    std::array<bool, kNumRobots> moving{};
    for (int i = 0; i < kNumRobots; ++i) {
      const RobotState& r = s.robots[i];
      moving[i] = r.active && Norm(Vec2{r.pose.x - mark.x, r.pose.y - mark.y}) < clear;
    }
    // Robots that must move are first taken out of the way, so a spot is
    // checked only against robots that stay and robots already placed.
    for (int i = 0; i < kNumRobots; ++i) {
      if (moving[i]) s.robots[i].active = false;
    }
    for (int i = 0; i < kNumRobots; ++i) {
      if (!moving[i]) continue;
      RobotState& r = s.robots[i];
      Vec2 d{r.pose.x - mark.x, r.pose.y - mark.y};
      if (Norm(d) < 1e-9) d = {-static_cast<double>(AttackSign(s, RobotAt(i).team)), 0.0};
      d = (1.0 / Norm(d)) * d;
      // First choice: out along its own bearing, clamped into the field. When that
      // spot is taken (another robot, a corner), the nearest free one round the
      // mark, then on wider rings. Deterministic: a fixed search order.
      const Vec2 p0 = mark + clear * d;
      Vec2 spot{std::clamp(p0.x, -f.HalfLength() + edge, f.HalfLength() - edge),
                std::clamp(p0.y, -f.HalfWidth() + edge, f.HalfWidth() - edge)};
      bool found = FreeSpot(spot, s, i, edge);
      constexpr int kSteps = 24;  // 15 degree steps
      for (int ring = 0; ring < 8 && !found; ++ring) {
        const double radius = clear + ring * config.robot.size_m;
        for (int k = 0; k <= kSteps && !found; ++k) {
          const double a = (k % 2 == 1 ? 1.0 : -1.0) * ((k + 1) / 2) * (2.0 * kPi / kSteps);
          const Vec2 u{d.x * std::cos(a) - d.y * std::sin(a),
                       d.x * std::sin(a) + d.y * std::cos(a)};
          const Vec2 q = mark + radius * u;
          if (FreeSpot(q, s, i, edge)) {
            spot = q;
            found = true;
          }
        }
      }
      if (!found) throw std::logic_error("free ball: no free spot for robot " + RobotName(i));
      r.pose.x = spot.x;
      r.pose.y = spot.y;
      r.twist = {};
      r.wheel = {};
      r.active = true;
    }
    Place(s);
  }

  // Goal line crossed by the whole ball -> the team attacking that goal scores.
  std::optional<TeamColor> GoalScored() const {
    const double x = state.ball.pos.x, r = config.ball.radius_m;
    const double hl = config.field.HalfLength();
    int goal_sign = 0;
    if (x - r > hl) goal_sign = +1;
    if (x + r < -hl) goal_sign = -1;
    if (goal_sign == 0) return std::nullopt;
    return AttackSign(state, TeamColor::kYellow) == goal_sign ? TeamColor::kYellow
                                                              : TeamColor::kBlue;
  }

  bool BallStuck() {
    const Vec2 v = state.ball.vel, d = state.ball.pos - anchor;
    const double slow_mps = config.referee.stuck_speed_mps, r = config.ball.radius_m;
    const bool slow = Dot(v, v) < slow_mps * slow_mps;
    // Pinned: jittering in place (fast but going nowhere) also counts.
    const bool pinned = Dot(d, d) < r * r;
    if (slow || pinned) {
      ++stuck;
    } else {
      stuck = 0;
      anchor = state.ball.pos;
    }
    return stuck >= config.referee.stuck_ticks;
  }

  StepEvents Referee() {
    StepEvents ev;
    if (!config.referee.enabled) return ev;
    if (const std::optional<TeamColor> scorer = GoalScored()) {
      if (*scorer == TeamColor::kYellow) {
        ++state.score.yellow;
      } else {
        ++state.score.blue;
      }
      ev.goal_for = scorer;
      ev.kickoff = true;
      PlaceKickoff(Opponent(*scorer));
    } else if (BallStuck()) {
      ev.free_ball = true;
      PlaceFreeBall();
    }
    const std::int64_t half_ticks = config.referee.half_ticks;
    if (config.referee.two_halves && state.half == 1 && state.tick == half_ticks) {
      ev.half_time = true;
      ev.kickoff = true;
      state.half = 2;
      if (config.referee.switch_sides_at_half) {
        state.yellow_defends_left = !state.yellow_defends_left;
      }
      // The team that did not kick off the first half kicks off the second.
      PlaceKickoff(Opponent(state.first_kickoff));
    }
    if (state.tick == (config.referee.two_halves ? 2 : 1) * half_ticks) ev.full_time = true;
    return ev;
  }
};

Sim::Sim(const SimConfig& config) : impl_(std::make_unique<Impl>(config)) {
  impl_->Place(KickoffState(impl_->config, TeamColor::kYellow, true));
}

Sim::~Sim() = default;
Sim::Sim(Sim&&) noexcept = default;
Sim& Sim::operator=(Sim&&) noexcept = default;

const WorldState& Sim::state() const { return impl_->state; }

const SimConfig& Sim::config() const { return impl_->config; }

std::int64_t Sim::stuck_ticks() const { return impl_->stuck; }

void Sim::SetState(const WorldState& s) {
  impl_->Validate(s);
  impl_->Place(s);
}

void Sim::RemoveRobot(int index) {
  if (index < 0 || index >= kNumRobots) throw std::invalid_argument("RemoveRobot: bad index");
  Impl& m = *impl_;
  m.robots[index]->SetEnabled(false);
  m.robots[index]->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  m.robots[index]->SetAngularVelocity(0.0f);
  RobotState& r = m.state.robots[index];
  r.active = false;
  r.twist = {};
  r.wheel = {};
}

StepEvents Sim::Step(const std::array<WheelCommand, kNumRobots>& commands) {
  for (int i = 0; i < kNumRobots; ++i) {
    if (!std::isfinite(commands[i].left_mps) || !std::isfinite(commands[i].right_mps)) {
      const std::string p = "commands[" + std::to_string(i) + "] (robot " + RobotName(i) + ").";
      RequireFinite(commands[i].left_mps, p + "left_mps");
      RequireFinite(commands[i].right_mps, p + "right_mps");
    }
  }
  Impl& m = *impl_;
  for (int i = 0; i < kNumRobots; ++i) {
    if (m.state.robots[i].active) m.Drive(i, commands[i]);
  }
  m.RollBall();
  const b2Vec2 bv = m.ball->GetLinearVelocity();
  const double ccd = m.config.continuous_above_mps * kScale;
  m.world->SetContinuousPhysics(
      static_cast<double>(bv.x) * bv.x + static_cast<double>(bv.y) * bv.y >= ccd * ccd);
  m.world->Step(kDt, m.config.velocity_iterations, m.config.position_iterations);
  m.ReadBack();
  ++m.state.tick;
  return m.Referee();
}

}  // namespace sb::sim

// Box2D 2.4.1 times every step, collide, solve, TOI pass and island with b2Timer
// (gettimeofday, about 55 clock reads a tick: a fifth of the tick on this VM) only to
// fill b2World::GetProfile(), which soccerbench never reads, and Debian's build cannot
// switch it off. These definitions replace the library's: libbox2d calls b2Timer
// through its PLT, so the executable's symbols take precedence (ELF interposition).
// The physics is untouched; tests/sim/box2d_timer_test.cc checks the replacement is
// in effect (GetProfile() stays zero). Defined here, in a file every sim user links,
// so that the linker always keeps them.
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }
