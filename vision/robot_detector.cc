#include "vision/robot_detector.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "common/angle.h"

namespace sb::vision {
namespace {

// Side of the square with the shape's area; a square's own side exactly, so the
// default pattern's limits are the same numbers as its patch side.
double SideOf(const PatternShape& s) {
  if (s.kind == ShapeKind::kRect && s.length_m == s.width_m) return s.length_m;
  return std::sqrt(s.Area());
}

}  // namespace

struct RobotDetector::Candidate {
  double err;
  int team;                // TeamColor index
  int id;                  // robot id
  std::vector<int> blobs;  // team blob first, then one per ID shape
  Pose2 pose;
};

RobotDetector::RobotDetector(const VisionConfig& config, const Calibration& calibration)
    : config_(config), calib_(calibration) {
  min_minor_m_ = std::numeric_limits<double>::infinity();
  for (const TeamColor tc : {TeamColor::kYellow, TeamColor::kBlue}) {
    const RobotPattern& p = config.patterns[static_cast<size_t>(tc)];
    const std::string who = std::string("pattern ") + p.name + " (" + TeamName(tc) + ")";
    const ColorClass team_class = config.colors.Require(TeamName(tc), who);
    Team t{tc,
           p.robot_height_m,
           p.robot_size_m,
           team_class,
           {team_class, p.team.offset},
           {},
           {},
           0,
           ScaleMap(calibration, p.robot_height_m)};
    const auto limit = [&](ColorClass c, const PatternShape& s) {
      Limits& l = t.limits[c];
      const double side = SideOf(s);
      l.min_side_m = l.used ? std::min(l.min_side_m, side) : side;
      l.max_side_m = l.used ? std::max(l.max_side_m, side) : side;
      l.min_minor_m = l.used ? std::min(l.min_minor_m, s.MinorExtent()) : s.MinorExtent();
      l.used = true;
      t.mask |= ClassBit(c);
      min_minor_m_ = std::min(min_minor_m_, s.MinorExtent());
    };
    limit(t.team_class, p.team);
    for (int id = 0; id < kRobotsPerTeam; ++id) {
      for (const PatternShape& s : p.ids[static_cast<size_t>(id)]) {
        const ColorClass c = config.colors.Require(s.color, who);
        t.ids[static_cast<size_t>(id)].push_back({c, s.offset});
        limit(c, s);
      }
    }
    mask_ |= t.mask;
    teams_.push_back(std::move(t));
  }
  // Constant per frame: the largest shape (blob size caps) and the full-frame seed
  // spacing at the smaller of both patterns' scales.
  double min_scale = std::numeric_limits<double>::infinity();
  for (const Team& t : teams_) {
    min_scale = std::min(min_scale, t.scale.min_px_per_m());
    for (const Limits& l : t.limits) {
      if (l.used) max_side_m_ = std::max(max_side_m_, l.max_side_m);
    }
  }
  patch_step_full_ = config.patch_seed_fraction * min_minor_m_ * min_scale;
}

cv::Rect RobotDetector::WindowAt(const Pose2& last, TeamColor team) const {
  const Team& t = teams_[static_cast<size_t>(team)];
  const cv::Point2d c = calib_.WorldToImage({last.x, last.y, t.top_m});
  const double s = t.scale.PxPerM(c);
  const double half =
      (0.5 * std::sqrt(2.0) * t.size_m + config_.robot_vmax_mps * config_.period_s + 0.01) * s;
  // Clamped in floating point before the cast (a far-off pose would overflow int).
  const cv::Size size = calib_.image_size();
  const double x0 = std::floor(c.x - half), y0 = std::floor(c.y - half);
  const double x1 = x0 + std::ceil(2 * half) + 1.0, y1 = y0 + std::ceil(2 * half) + 1.0;
  if (!(x1 > 0.0 && y1 > 0.0 && x0 < size.width && y0 < size.height)) return {};
  const auto clamp = [](double v, int hi) {
    return static_cast<int>(std::clamp(v, 0.0, 1.0 * hi));
  };
  const int l = clamp(x0, size.width), tp = clamp(y0, size.height);
  return cv::Rect(l, tp, clamp(x1, size.width) - l, clamp(y1, size.height) - tp);
}

bool RobotDetector::ShapeLike(const Team& t, const Blob& b) const {
  if (b.capped) return false;
  const Limits& l = t.limits[b.color];
  if (!l.used) return false;
  const double s = t.scale.PxPerM(b.centroid);
  // Limits hold the sides of squares of the shapes' areas (smallest, largest).
  const double lo = l.min_side_m * s, hi = l.max_side_m * s;
  if (b.area < config_.patch_min_area * (lo * lo) || b.area > config_.patch_max_area * (hi * hi)) {
    return false;
  }
  // A square has axis variance side^2/12, a disc d^2/16; reject thin slivers (lines, edges).
  return std::sqrt(b.var_minor) > 0.15 * (l.min_minor_m * s);
}

int RobotDetector::Fit(const BlobFinder& finder, const std::vector<int>& ids,
                       std::vector<bool>* used, std::array<RobotDetection, kNumRobots>* out) const {
  used->resize(finder.blobs().size(), false);
  struct Seen {
    int blob;
    Vec2 w;
  };
  std::vector<Candidate> cands;
  const double tol = config_.pair_tolerance_m;
  for (const Team& t : teams_) {
    std::vector<Seen> anchors, marks;
    for (int id : ids) {
      const Blob& b = finder.blobs()[id];
      if ((*used)[id] || !(t.mask & ClassBit(b.color)) || !ShapeLike(t, b)) continue;
      const Vec2 w = calib_.ImageToWorld(b.centroid, t.top_m);
      (b.color == t.team_class ? anchors : marks).push_back({id, w});
    }
    for (const Seen& a : anchors) {
      for (int rid = 0; rid < kRobotsPerTeam; ++rid) {
        if ((*out)[RobotIndex({t.color, rid})].found) continue;
        const std::vector<Shape>& shapes = t.ids[static_cast<size_t>(rid)];
        // Model points (team shape first) and, per ID shape, the marks at its distance.
        std::vector<Vec2> model{t.team.offset};
        std::vector<std::vector<int>> options(shapes.size());
        bool possible = true;
        for (size_t k = 0; k < shapes.size() && possible; ++k) {
          model.push_back(shapes[k].offset);
          const double want = Norm(shapes[k].offset - t.team.offset);
          for (int m = 0; m < static_cast<int>(marks.size()); ++m) {
            if (finder.blobs()[marks[m].blob].color != shapes[k].color) continue;
            if (std::abs(Norm(marks[m].w - a.w) - want) <= tol) options[k].push_back(m);
          }
          possible = !options[k].empty();
        }
        if (!possible) continue;
        std::vector<int> pick(shapes.size());
        std::vector<Vec2> obs(model.size());
        obs[0] = a.w;
        const std::function<void(size_t)> assign = [&](size_t k) {
          if (k == shapes.size()) {
            // Error: the worst mismatch of any distance between two shape centres.
            double err = 0;
            for (size_t i = 0; i < obs.size(); ++i) {
              for (size_t j = i + 1; j < obs.size(); ++j) {
                err = std::max(err, std::abs(Norm(obs[j] - obs[i]) - Norm(model[j] - model[i])));
              }
            }
            if (err > tol) return;
            // Rigid fit: world = R model + c, least squares. Two points: the exact
            // direction between them (no rounding from the cross/dot sums).
            const double n = static_cast<double>(obs.size());
            Vec2 om{0, 0}, mm{0, 0};
            for (size_t i = 0; i < obs.size(); ++i) {
              om = om + obs[i];
              mm = mm + model[i];
            }
            om = (1.0 / n) * om;
            mm = (1.0 / n) * mm;
            double theta;
            if (obs.size() == 2) {
              const Vec2 d = obs[1] - obs[0], e = model[1] - model[0];
              theta = std::atan2(d.y, d.x) - std::atan2(e.y, e.x);
            } else {
              double sc = 0, sd = 0;
              for (size_t i = 0; i < obs.size(); ++i) {
                const Vec2 p = model[i] - mm, q = obs[i] - om;
                sd += p.x * q.x + p.y * q.y;
                sc += p.x * q.y - p.y * q.x;
              }
              theta = std::atan2(sc, sd);
            }
            const double c = std::cos(theta), s = std::sin(theta);
            const Vec2 centre{om.x - (c * mm.x - s * mm.y), om.y - (s * mm.x + c * mm.y)};
            // Distances cannot tell a pattern from its mirror image (an id from
            // another whose colours swap sides): the fit's own residual can.
            for (size_t i = 0; i < obs.size(); ++i) {
              const Vec2 fit{centre.x + c * model[i].x - s * model[i].y,
                             centre.y + s * model[i].x + c * model[i].y};
              err = std::max(err, Norm(fit - obs[i]));
            }
            if (err > tol) return;
            Candidate cand{err, static_cast<int>(t.color), rid, {a.blob}, {}};
            for (const int m : pick) cand.blobs.push_back(marks[m].blob);
            cand.pose = {centre.x, centre.y, WrapAngle(theta)};
            cands.push_back(std::move(cand));
            return;
          }
          for (const int m : options[k]) {
            if (std::find(pick.begin(), pick.begin() + static_cast<long>(k), m) !=
                pick.begin() + static_cast<long>(k)) {
              continue;
            }
            pick[k] = m;
            obs[k + 1] = marks[m].w;
            assign(k + 1);
          }
        };
        assign(0);
      }
    }
  }
  std::stable_sort(cands.begin(), cands.end(),
                   [](const Candidate& a, const Candidate& b) { return a.err < b.err; });
  int added = 0;
  for (const Candidate& c : cands) {
    RobotDetection& d = (*out)[RobotIndex({static_cast<TeamColor>(c.team), c.id})];
    if (d.found) continue;
    if (std::any_of(c.blobs.begin(), c.blobs.end(), [&](int b) { return (*used)[b]; })) continue;
    for (const int b : c.blobs) (*used)[b] = true;
    d.found = true;
    d.id = {static_cast<TeamColor>(c.team), c.id};
    d.pose = c.pose;
    d.px = calib_.WorldToImage({c.pose.x, c.pose.y, teams_[static_cast<size_t>(c.team)].top_m});
    ++added;
  }
  return added;
}

std::array<RobotDetection, kNumRobots> RobotDetector::Detect(
    BlobFinder* finder, const std::array<RobotDetection, kNumRobots>& last) const {
  std::array<RobotDetection, kNumRobots> out;
  for (int i = 0; i < kNumRobots; ++i) out[i].id = RobotAt(i);
  // Growing stops at four times the largest shape the search area can show (the
  // larger of both patterns' scales: nearer the camera, bigger blobs).
  const auto max_area_in = [&](const cv::Rect& area) {
    double s = 0;
    for (const Team& t : teams_) s = std::max(s, t.scale.MaxPxPerM(area));
    const double side = max_side_m_ * s;
    return static_cast<int>(std::min(4.0 * config_.patch_max_area * side * side + 400.0, 1e9));
  };
  std::vector<int> ids;
  std::array<cv::Rect, kNumRobots> windows{};
  std::vector<bool> used;  // blobs taken by a robot this frame
  if (config_.use_windows) {
    for (int i = 0; i < kNumRobots; ++i) {
      if (!last[i].found) continue;
      const Team& t = teams_[static_cast<size_t>(RobotAt(i).team)];
      windows[i] = WindowAt(last[i].pose, t.color);
      if (windows[i].empty()) continue;
      const int max_area = max_area_in(windows[i]);
      const double step = config_.patch_seed_fraction * min_minor_m_ *
                          t.scale.PxPerM(0.5 * (windows[i].tl() + windows[i].br()));
      for (int b : finder->Find(windows[i], step, mask_, max_area)) {
        if (std::find(ids.begin(), ids.end(), b) == ids.end()) ids.push_back(b);
      }
    }
    Fit(*finder, ids, &used, &out);
  }
  const bool missing =
      std::any_of(out.begin(), out.end(), [](const RobotDetection& d) { return !d.found; });
  if (missing) {
    std::array<bool, kNumRobots> before{};
    for (int i = 0; i < kNumRobots; ++i) before[i] = out[i].found;
    const cv::Rect full({0, 0}, calib_.image_size());
    finder->Find(full, patch_step_full_, mask_, max_area_in(full));
    std::vector<int> all;
    for (int b = 0; b < static_cast<int>(finder->blobs().size()); ++b) {
      if (mask_ & ClassBit(finder->blobs()[b].color)) all.push_back(b);
    }
    // Shapes of robots found in their windows stay theirs.
    Fit(*finder, all, &used, &out);
    for (int i = 0; i < kNumRobots; ++i) out[i].fallback = out[i].found && !before[i];
  }
  for (int i = 0; i < kNumRobots; ++i) out[i].window = windows[i];
  return out;
}

}  // namespace sb::vision
