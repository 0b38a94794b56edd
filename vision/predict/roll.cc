#include "vision/predict/roll.h"

#include <array>
#include <cmath>
#include <limits>

namespace sb::predict {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A corner wedge or a degenerate config could keep a ball bouncing in place;
// after this many contacts in one call it is put to rest.
constexpr int kMaxBounces = 32;

// Where a wall applies (checked at the contact point of the ball centre).
enum class WallKind { kAlways, kGoalLine, kGoalSide };

// Constraint on the ball centre: Dot(n, p) <= d, n the unit outward normal.
struct Wall {
  Vec2 n;
  double d = 0.0;
  WallKind kind = WallKind::kAlways;
};

struct Walls {
  std::array<Wall, 12> w{};
  int count = 0;
  double goal_half_m = 0.0;  // |y| below this at the goal line: the ball enters the goal
  double line_x_m = 0.0;     // |x| beyond this: the ball centre is past the goal-line walls
};

Walls MakeWalls(const FieldGeometry& f, const BallParams& p) {
  const double r = p.radius_m;
  const double hl = f.HalfLength(), hw = f.HalfWidth(), hg = f.HalfGoal();
  Walls ws;
  ws.goal_half_m = hg - r;
  ws.line_x_m = hl - r;
  auto add = [&ws](Vec2 n, double d, WallKind k) { ws.w[ws.count++] = Wall{n, d, k}; };
  add({0, 1}, hw - r, WallKind::kAlways);  // side walls
  add({0, -1}, hw - r, WallKind::kAlways);
  add({1, 0}, hl - r, WallKind::kGoalLine);  // goal-line walls, open in the mouth
  add({-1, 0}, hl - r, WallKind::kGoalLine);
  if (f.goal_depth_m > 0.0 && hg > r) {
    add({0, 1}, hg - r, WallKind::kGoalSide);  // goal side walls (posts extended)
    add({0, -1}, hg - r, WallKind::kGoalSide);
    add({1, 0}, hl + f.goal_depth_m - r, WallKind::kAlways);  // goal back walls
    add({-1, 0}, hl + f.goal_depth_m - r, WallKind::kAlways);
  }
  if (f.corner_m > 0.0) {
    // Hypotenuse sx·x + sy·y = hl + hw - c; the centre stays r away from it.
    const double k = 1.0 / std::sqrt(2.0);
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        add({sx * k, sy * k}, (hl + hw - f.corner_m) * k - r, WallKind::kAlways);
      }
    }
  }
  return ws;
}

// The small margin keeps a ball that has just bounced off one goal wall (its centre
// exactly on it) from also meeting the other one at the mouth's edge.
bool Active(const Walls& ws, const Wall& w, Vec2 at) {
  constexpr double kEps = 1e-9;
  switch (w.kind) {
    case WallKind::kGoalLine:
      return std::abs(at.y) > ws.goal_half_m + kEps;
    case WallKind::kGoalSide:
      return std::abs(at.x) > ws.line_x_m + kEps;
    case WallKind::kAlways:
      break;
  }
  return true;
}

// Time to roll arc length l from speed s with deceleration a (l within reach).
double TimeForLength(double l, double s, double a) {
  if (l <= 0.0) return 0.0;
  if (a <= 0.0) return l / s;
  return 2.0 * l / (s + std::sqrt(std::max(0.0, s * s - 2.0 * a * l)));
}

// One straight piece of the path: from `start` along unit `dir` at speed `speed`,
// decelerating at `decel`, for `duration` seconds (arc length `length`), from t0.
struct Segment {
  Vec2 start;
  Vec2 dir;
  double speed = 0.0;
  double decel = 0.0;
  double t0 = 0.0;
  double duration = 0.0;
  double length = 0.0;
};

// Rolls b for dt seconds, calling visit(segment) for each straight piece; visit
// returning true stops the walk early.
template <class Visit>
RollResult Walk(const BallState& b, double dt, const FieldGeometry& f, const BallParams& p,
                Visit&& visit) {
  RollResult res;
  res.state = b;
  if (!(dt > 0.0)) return res;
  const Walls ws = MakeWalls(f, p);
  const double a = std::max(0.0, p.rolling_decel_mps2);
  const double e = p.wall_restitution;
  Vec2 pos = b.pos, v = b.vel;
  double t = 0.0;
  while (true) {
    const double s = Norm(v);
    if (!(s > p.stop_speed_mps) || res.bounces >= kMaxBounces) {
      v = {0.0, 0.0};
      res.stopped = true;
      break;
    }
    const Vec2 u = (1.0 / s) * v;
    const double t_stop = a > 0.0 ? s / a : kInf;
    const double t_seg = std::min(dt - t, t_stop);
    const double l_seg = s * t_seg - 0.5 * a * t_seg * t_seg;
    // The first active wall the centre reaches along the path.
    double best_l = l_seg;
    const Wall* hit = nullptr;
    for (int k = 0; k < ws.count; ++k) {
      const Wall& w = ws.w[k];
      const double nu = Dot(w.n, u);
      if (nu <= 1e-12) continue;  // moving along or away from this wall
      const double gap = w.d - Dot(w.n, pos);
      // The goal walls only exist on one side of the mouth: a ball already past one
      // is in the region where it does not apply (in the goal, or in the field).
      if (w.kind != WallKind::kAlways && gap < -1e-12) continue;
      // Already past an outer wall and moving out (noisy estimate): bounce at once.
      const double l_hit = std::max(0.0, gap / nu);
      if (l_hit > best_l) continue;
      if (!Active(ws, w, pos + l_hit * u)) continue;
      best_l = l_hit;
      hit = &w;
    }
    const double t_piece = hit != nullptr ? TimeForLength(best_l, s, a) : t_seg;
    Segment seg{pos, u, s, a, t, t_piece, best_l};
    if (visit(seg)) {
      res.state = {pos, v};
      return res;
    }
    pos = pos + best_l * u;
    t += t_piece;
    const double s_after = std::max(0.0, s - a * t_piece);
    if (hit == nullptr) {
      const bool stopped = t_seg >= t_stop;
      v = stopped ? Vec2{0.0, 0.0} : s_after * u;
      res.stopped = stopped;
      break;
    }
    // Bounce: v' = v - (1+e)(v·n)n, i.e. v' = (I - (1+e) n nᵀ) v.
    v = s_after * u;
    const Vec2 n = hit->n;
    v = v - ((1.0 + e) * Dot(v, n)) * n;
    Eigen::Matrix2d m = Eigen::Matrix2d::Identity();
    const Eigen::Vector2d ne(n.x, n.y);
    m -= (1.0 + e) * ne * ne.transpose();
    res.velocity_map = m * res.velocity_map;
    ++res.bounces;
    if (t >= dt) break;
  }
  res.state = {pos, v};
  return res;
}

}  // namespace

RollResult RollBallDetailed(const BallState& b, double dt_s, const FieldGeometry& f,
                            const BallParams& p) {
  return Walk(b, dt_s, f, p, [](const Segment&) { return false; });
}

BallState RollBall(const BallState& b, double dt_s, const FieldGeometry& f, const BallParams& p) {
  return RollBallDetailed(b, dt_s, f, p).state;
}

double TimeToReachRolling(const BallState& b, Vec2 point, double radius_m, const FieldGeometry& f,
                          const BallParams& p, double max_horizon_s) {
  const double r2 = radius_m * radius_m;
  const Vec2 d0 = point - b.pos;
  if (Dot(d0, d0) <= r2) return 0.0;
  double found = kInf;
  Walk(b, max_horizon_s, f, p, [&](const Segment& s) {
    // First arc length l in [0, length] with |start + l·dir - point| <= radius.
    const Vec2 w = point - s.start;
    const double bq = Dot(w, s.dir);
    const double c = Dot(w, w) - r2;
    const double disc = bq * bq - c;
    if (disc < 0.0) return false;
    const double l = c <= 0.0 ? 0.0 : bq - std::sqrt(disc);
    if (l < 0.0 || l > s.length) return false;
    found = s.t0 + TimeForLength(l, s.speed, s.decel);
    return true;
  });
  return found;
}

double StopDistance(double speed_mps, const BallParams& p) {
  if (p.rolling_decel_mps2 <= 0.0) return kInf;
  return speed_mps * speed_mps / (2.0 * p.rolling_decel_mps2);
}

}  // namespace sb::predict
