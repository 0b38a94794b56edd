#include "common/pattern.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/angle.h"

namespace sb {
namespace {

// Boundary points of a shape in the robot frame, about every 0.5 mm: enough to
// decide overlap and spacing of shapes a few centimetres across.
std::vector<Vec2> Outline(const PatternShape& s) {
  std::vector<Vec2> pts;
  if (s.kind == ShapeKind::kCircle) {
    const double r = 0.5 * s.length_m;
    const int n = std::max(16, static_cast<int>(std::ceil(2 * kPi * r / 0.0005)));
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * i / n;
      pts.push_back({s.offset.x + r * std::cos(a), s.offset.y + r * std::sin(a)});
    }
    return pts;
  }
  const double c = std::cos(DegToRad(s.rotation_deg)), sn = std::sin(DegToRad(s.rotation_deg));
  const double hl = 0.5 * s.length_m, hw = 0.5 * s.width_m;
  const auto add = [&](double u, double v) {
    pts.push_back({s.offset.x + c * u - sn * v, s.offset.y + sn * u + c * v});
  };
  const int nl = std::max(2, static_cast<int>(std::ceil(s.length_m / 0.0005)));
  const int nw = std::max(2, static_cast<int>(std::ceil(s.width_m / 0.0005)));
  for (int i = 0; i <= nl; ++i) {
    const double u = -hl + s.length_m * i / nl;
    add(u, -hw);
    add(u, hw);
  }
  for (int i = 1; i < nw; ++i) {
    const double v = -hw + s.width_m * i / nw;
    add(-hl, v);
    add(hl, v);
  }
  return pts;
}

// Signed distance-like test: true when p is inside s or within `gap` of it.
bool Near(const PatternShape& s, Vec2 p, double gap) {
  const Vec2 d = p - s.offset;
  if (s.kind == ShapeKind::kCircle) return Norm(d) <= 0.5 * s.length_m + gap;
  const double c = std::cos(DegToRad(s.rotation_deg)), sn = std::sin(DegToRad(s.rotation_deg));
  const double u = c * d.x + sn * d.y, v = -sn * d.x + c * d.y;
  const double du = std::max(0.0, std::abs(u) - 0.5 * s.length_m);
  const double dv = std::max(0.0, std::abs(v) - 0.5 * s.width_m);
  return std::hypot(du, dv) <= gap;
}

std::string ShapeField(int id, int k) {
  if (id < 0) return "team";
  return "ids." + std::to_string(id) + "[" + std::to_string(k) + "]";
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

bool PatternShape::Contains(double lx, double ly) const {
  const double dx = lx - offset.x, dy = ly - offset.y;
  if (kind == ShapeKind::kCircle) {
    const double r = 0.5 * length_m;
    return dx * dx + dy * dy <= r * r;
  }
  if (rotation_deg == 0) return std::abs(dx) <= 0.5 * length_m && std::abs(dy) <= 0.5 * width_m;
  const double a = DegToRad(rotation_deg);
  const double c = std::cos(a), s = std::sin(a);
  return std::abs(c * dx + s * dy) <= 0.5 * length_m && std::abs(-s * dx + c * dy) <= 0.5 * width_m;
}

double PatternShape::Area() const {
  return kind == ShapeKind::kCircle ? 0.25 * kPi * length_m * length_m : length_m * width_m;
}

double PatternShape::MinorExtent() const {
  return kind == ShapeKind::kCircle ? length_m : std::min(length_m, width_m);
}

std::vector<std::string> IdColors(const RobotPattern& p) {
  std::vector<std::string> out;
  for (const auto& shapes : p.ids) {
    for (const PatternShape& s : shapes) {
      if (std::find(out.begin(), out.end(), s.color) == out.end()) out.push_back(s.color);
    }
  }
  return out;
}

std::vector<PatternPoint> IdPoints(const RobotPattern& p, int id) {
  std::vector<PatternPoint> pts;
  for (const PatternShape& s : p.ids[static_cast<size_t>(id)]) {
    pts.push_back({s.color, s.offset - p.team.offset});
  }
  return pts;
}

bool MatchUnderRotation(const std::vector<PatternPoint>& a, const std::vector<PatternPoint>& b,
                        double tolerance_m, bool skip_identity, double* turn_rad) {
  if (a.empty() || a.size() > b.size()) return false;
  // The point of `a` farthest from the team shape fixes the candidate turns.
  size_t far = 0;
  for (size_t i = 1; i < a.size(); ++i) {
    if (Norm(a[i].rel) > Norm(a[far].rel)) far = i;
  }
  const double ra = Norm(a[far].rel);
  std::vector<double> turns;
  if (ra <= tolerance_m) {
    turns.push_back(0.0);  // every point sits on the team shape: any turn fits
  } else {
    for (size_t j = 0; j < b.size(); ++j) {
      if (b[j].color != a[far].color || std::abs(Norm(b[j].rel) - ra) > tolerance_m) continue;
      if (skip_identity && j == far) continue;
      turns.push_back(std::atan2(b[j].rel.y, b[j].rel.x) - std::atan2(a[far].rel.y, a[far].rel.x));
    }
  }
  for (const double t : turns) {
    const double c = std::cos(t), s = std::sin(t);
    std::vector<bool> taken(b.size(), false);
    bool ok = true;
    for (const PatternPoint& p : a) {
      const Vec2 q{c * p.rel.x - s * p.rel.y, s * p.rel.x + c * p.rel.y};
      int best = -1;
      double best_d = tolerance_m;
      for (size_t j = 0; j < b.size(); ++j) {
        if (taken[j] || b[j].color != p.color) continue;
        const double d = Norm(b[j].rel - q);
        if (d <= best_d) {
          best_d = d;
          best = static_cast<int>(j);
        }
      }
      if (best < 0) {
        ok = false;
        break;
      }
      taken[static_cast<size_t>(best)] = true;
    }
    if (ok) {
      *turn_rad = WrapAngle(t);
      return true;
    }
  }
  return false;
}

void RobotPattern::Validate(double tolerance_m, double gap_m) const {
  const auto fail = [](const std::string& field, const std::string& message) {
    throw std::invalid_argument(field + ": " + message);
  };
  if (!(Finite(robot_size_m) && robot_size_m > 0.01 && robot_size_m <= 0.3)) {
    fail("robot.size_m", "must be in (0.01, 0.3] m");
  }
  if (!(Finite(robot_height_m) && robot_height_m > 0.005 && robot_height_m <= 0.3)) {
    fail("robot.height_m", "must be in (0.005, 0.3] m");
  }
  if (!(Finite(ball_diameter_m) && ball_diameter_m > 0.005 && ball_diameter_m <= 0.2)) {
    fail("ball_diameter_m", "must be in (0.005, 0.2] m");
  }
  struct Entry {
    const PatternShape* shape;
    std::string field;
    std::string color;  // the team shape is "team" here
  };
  const double half = 0.5 * robot_size_m;
  for (int id = 0; id < kRobotsPerTeam; ++id) {
    if (ids[static_cast<size_t>(id)].empty()) {
      fail("ids." + std::to_string(id), "needs at least one ID shape (heading and id)");
    }
    if (ids[static_cast<size_t>(id)].size() > 8) {
      fail("ids." + std::to_string(id), "at most 8 ID shapes");
    }
  }
  std::vector<std::vector<Entry>> robots(kRobotsPerTeam);
  for (int id = 0; id < kRobotsPerTeam; ++id) {
    robots[static_cast<size_t>(id)].push_back({&team, "team", "team"});
    for (size_t k = 0; k < ids[static_cast<size_t>(id)].size(); ++k) {
      const PatternShape& s = ids[static_cast<size_t>(id)][k];
      robots[static_cast<size_t>(id)].push_back({&s, ShapeField(id, static_cast<int>(k)), s.color});
    }
  }
  for (const auto& robot : robots) {
    for (const Entry& e : robot) {
      const PatternShape& s = *e.shape;
      if (!(Finite(s.length_m) && s.length_m > 0.002 && Finite(s.width_m) && s.width_m > 0.002)) {
        fail(e.field + ".size_m", "sides must be at least 2 mm");
      }
      if (!(Finite(s.offset.x) && Finite(s.offset.y))) fail(e.field + ".offset_m", "not finite");
      if (!Finite(s.rotation_deg) || std::abs(s.rotation_deg) > 360) {
        fail(e.field + ".rotation_deg", "must be a finite angle within +-360 deg");
      }
      if (e.color != "team") {
        if (s.color.empty()) fail(e.field + ".color", "missing");
        if (s.color == kBallClass || s.color == "yellow" || s.color == "blue" ||
            s.color == "none") {
          fail(e.field + ".color", "'" + s.color +
                                       "' is the ball's or a team's colour; ID shapes need "
                                       "their own colours");
        }
      }
      for (const Vec2& p : Outline(s)) {
        if (std::abs(p.x) > half + 1e-9 || std::abs(p.y) > half + 1e-9) {
          std::ostringstream os;
          os << "leaves the robot top (" << robot_size_m * 1000 << " mm square)";
          fail(e.field, os.str());
        }
      }
    }
    for (size_t i = 0; i < robot.size(); ++i) {
      for (size_t j = i + 1; j < robot.size(); ++j) {
        const PatternShape& a = *robot[i].shape;
        const PatternShape& b = *robot[j].shape;
        const bool same = robot[i].color == robot[j].color;
        const double gap = same ? gap_m : 0.0;
        bool touch = Near(a, b.offset, gap) || Near(b, a.offset, gap);
        for (const Vec2& p : Outline(a)) touch = touch || Near(b, p, gap);
        for (const Vec2& p : Outline(b)) touch = touch || Near(a, p, gap);
        if (touch) {
          std::ostringstream os;
          if (same) {
            os << "lies within " << gap_m * 1000 << " mm of " << robot[i].field
               << " of the same colour (they would be seen as one)";
          } else {
            os << "overlaps " << robot[i].field;
          }
          fail(robot[j].field, os.str());
        }
      }
    }
  }
  // Heading: no turn but the identity maps an id's shapes onto themselves.
  constexpr double kMinTurn = 15.0 * kPi / 180.0;
  for (int id = 0; id < kRobotsPerTeam; ++id) {
    const std::vector<PatternPoint> pts = IdPoints(*this, id);
    double far = 0;
    for (const PatternPoint& p : pts) far = std::max(far, Norm(p.rel));
    if (far <= 2 * tolerance_m) {
      fail("ids." + std::to_string(id),
           "every ID shape lies within " + std::to_string(2 * tolerance_m * 1000).substr(0, 4) +
               " mm of the team shape: the heading cannot be measured");
    }
    double turn = 0;
    if (MatchUnderRotation(pts, pts, tolerance_m, true, &turn) && std::abs(turn) > kMinTurn) {
      std::ostringstream os;
      os << "heading ambiguous: the pattern looks the same turned by "
         << std::lround(RadToDeg(turn)) << " deg";
      fail("ids." + std::to_string(id), os.str());
    }
  }
  // Ids: no turn maps one id's shapes onto (a part of) another's.
  for (int a = 0; a < kRobotsPerTeam; ++a) {
    for (int b = 0; b < kRobotsPerTeam; ++b) {
      if (a == b) continue;
      const std::vector<PatternPoint> pa = IdPoints(*this, a), pb = IdPoints(*this, b);
      if (pa.size() > pb.size() || (pa.size() == pb.size() && a > b)) continue;
      double turn = 0;
      if (MatchUnderRotation(pa, pb, tolerance_m, false, &turn)) {
        std::ostringstream os;
        os << "ids " << std::min(a, b) << " and " << std::max(a, b) << " cannot be told apart: ";
        if (pa.size() == pb.size() && std::abs(RadToDeg(turn)) < 1.0) {
          os << "both have the same shapes in the same colours";
        } else if (pa.size() == pb.size()) {
          os << "id " << a << " turned by " << std::lround(RadToDeg(turn)) << " deg looks like id "
             << b;
        } else {
          os << "id " << a << "'s shapes are a part of id " << b << "'s";
        }
        fail("ids", os.str());
      }
    }
  }
}

}  // namespace sb
