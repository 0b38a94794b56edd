#include "common/landmarks.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/angle.h"

namespace sb {
namespace {

std::string Place(double sy, double sx) {
  return std::string(sy > 0 ? "top" : "bottom") + (sx > 0 ? "_right" : "_left");
}

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::vector<NamedLandmark> FieldLandmarks(const FieldGeometry& f) {
  std::vector<NamedLandmark> out;
  auto add = [&out](std::string name, Vec3 p, bool target = true) {
    out.push_back({std::move(name), p, target});
  };
  const double hl = f.HalfLength(), hw = f.HalfWidth(), hg = f.HalfGoal();
  const double c = f.corner_m, h = f.wall_height_m, r = f.center_circle_radius_m;
  const double ad = f.goal_area_depth_m, aw = 0.5 * f.goal_area_width_m;
  // The calibration targets, in the order camera::LandmarkPoints has always had
  // (the fitted calibrations and pinned match hashes depend on it).
  add("centre_spot", {0, 0, 0});
  static const char* const kCircle[8] = {"right", "top_right",   "top",    "top_left",
                                         "left",  "bottom_left", "bottom", "bottom_right"};
  for (int k = 0; k < 8; ++k) {  // every 45 deg, from +x counter-clockwise
    const double a = k * kPi / 4.0;
    add(std::string("centre_circle_") + kCircle[k], {r * std::cos(a), r * std::sin(a), 0});
  }
  for (double sy : {-1.0, 1.0}) {
    add(std::string("centre_line_") + (sy > 0 ? "top" : "bottom"), {0, sy * hw, 0});
  }
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const std::string at = Place(sy, sx);
      add("goal_post_" + at, {sx * hl, sy * hg, 0});
      add("goal_post_" + at + "_wall_top", {sx * hl, sy * hg, h});
      add("goal_back_" + at, {sx * (hl + f.goal_depth_m), sy * hg, 0});
      add("goal_area_line_" + at, {sx * hl, sy * aw, 0});  // goal area meets the goal line
      add("goal_area_corner_" + at, {sx * (hl - ad), sy * aw, 0});
      add("corner_triangle_" + at + "_end", {sx * hl, sy * (hw - c), 0});  // on the goal line
      add("corner_triangle_" + at + "_side", {sx * (hl - c), sy * hw, 0});
      add("corner_triangle_" + at + "_end_wall_top", {sx * hl, sy * (hw - c), h});
      add("corner_triangle_" + at + "_side_wall_top", {sx * (hl - c), sy * hw, h});
    }
  }
  // Real frames only: the walls' meeting point behind each corner triangle, the
  // free-ball marks and the penalty marks (not painted by the renderer).
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      add("field_corner_" + Place(sy, sx), {sx * hl, sy * hw, 0}, false);
      add("field_corner_" + Place(sy, sx) + "_wall_top", {sx * hl, sy * hw, h}, false);
    }
  }
  for (const Vec2& m : f.FreeBallMarks()) {
    add("free_ball_" + Place(m.y, m.x), {m.x, m.y, 0}, false);
  }
  // VSSS penalty marks: on the x axis, level with the free-ball marks.
  const double px = f.FreeBallMarks()[3].x;
  add("penalty_mark_left", {-px, 0, 0}, false);
  add("penalty_mark_right", {px, 0, 0}, false);
  return out;
}

const NamedLandmark* FindLandmark(const std::vector<NamedLandmark>& table, std::string_view name) {
  for (const NamedLandmark& l : table) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

std::vector<std::string> CloseLandmarkNames(const std::vector<NamedLandmark>& table,
                                            std::string_view name, int max) {
  std::vector<std::pair<std::size_t, const std::string*>> ranked;
  for (const NamedLandmark& l : table) ranked.emplace_back(EditDistance(name, l.name), &l.name);
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (const auto& [d, n] : ranked) {
    if (static_cast<int>(out.size()) >= max) break;
    out.push_back(*n);
  }
  return out;
}

}  // namespace sb
