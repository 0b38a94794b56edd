#include "vision/robot_detector.h"

#include <algorithm>
#include <cmath>

#include "common/angle.h"

namespace sb::vision {
namespace {

constexpr unsigned kPatchMask = ClassBit(ColorClass::kYellow) | ClassBit(ColorClass::kBlue) |
                                ClassBit(ColorClass::kRed) | ClassBit(ColorClass::kGreen) |
                                ClassBit(ColorClass::kMagenta);

bool IsTeam(ColorClass c) { return c == ColorClass::kYellow || c == ColorClass::kBlue; }

int IdOf(ColorClass c) {
  switch (c) {
    case ColorClass::kRed:
      return 0;
    case ColorClass::kGreen:
      return 1;
    case ColorClass::kMagenta:
      return 2;
    default:
      return -1;
  }
}

}  // namespace

RobotDetector::RobotDetector(const VisionConfig& config, const Calibration& calibration)
    : config_(config),
      calib_(calibration),
      scale_(calibration, config.robot.size_m),
      top_m_(config.robot.size_m) {}

cv::Rect RobotDetector::WindowAt(const Pose2& last) const {
  const cv::Point2d c = calib_.WorldToImage({last.x, last.y, top_m_});
  const double s = scale_.PxPerM(c);
  const double half = (0.5 * std::sqrt(2.0) * config_.robot.size_m +
                       config_.robot_vmax_mps * config_.period_s + 0.01) *
                      s;
  // Clamped in floating point before the cast (a far-off pose would overflow int).
  const cv::Size size = calib_.image_size();
  const double x0 = std::floor(c.x - half), y0 = std::floor(c.y - half);
  const double x1 = x0 + std::ceil(2 * half) + 1.0, y1 = y0 + std::ceil(2 * half) + 1.0;
  if (!(x1 > 0.0 && y1 > 0.0 && x0 < size.width && y0 < size.height)) return {};
  const auto clamp = [](double v, int hi) {
    return static_cast<int>(std::clamp(v, 0.0, 1.0 * hi));
  };
  const int l = clamp(x0, size.width), t = clamp(y0, size.height);
  return cv::Rect(l, t, clamp(x1, size.width) - l, clamp(y1, size.height) - t);
}

bool RobotDetector::IsPatchLike(const Blob& b) const {
  if (b.capped) return false;
  const double side = config_.patch_size_m * scale_.PxPerM(b.centroid);
  const double nominal = side * side;
  if (b.area < config_.patch_min_area * nominal || b.area > config_.patch_max_area * nominal) {
    return false;
  }
  // A square has axis variance side^2/12; reject thin slivers (lines, edges).
  return std::sqrt(b.var_minor) > 0.15 * side;
}

int RobotDetector::Pair(const BlobFinder& finder, const std::vector<int>& ids,
                        std::vector<bool>* used,
                        std::array<RobotDetection, kNumRobots>* out) const {
  used->resize(finder.blobs().size(), false);
  struct Patch {
    int blob;
    Vec2 w;
  };
  std::vector<Patch> teams, marks;
  for (int id : ids) {
    const Blob& b = finder.blobs()[id];
    if ((*used)[id] || !IsPatchLike(b)) continue;
    const Vec2 w = calib_.ImageToWorld(b.centroid, top_m_);
    (IsTeam(b.color) ? teams : marks).push_back({id, w});
  }
  struct Candidate {
    double err;
    int t, m;
  };
  std::vector<Candidate> cands;
  const double want = 2.0 * config_.patch_offset_m;
  for (int t = 0; t < static_cast<int>(teams.size()); ++t) {
    for (int m = 0; m < static_cast<int>(marks.size()); ++m) {
      const double err = std::abs(Norm(marks[m].w - teams[t].w) - want);
      if (err <= config_.pair_tolerance_m) cands.push_back({err, t, m});
    }
  }
  std::stable_sort(cands.begin(), cands.end(),
                   [](const Candidate& a, const Candidate& b) { return a.err < b.err; });
  std::vector<bool> used_t(teams.size(), false), used_m(marks.size(), false);
  int added = 0;
  for (const Candidate& c : cands) {
    if (used_t[c.t] || used_m[c.m]) continue;
    const Blob& tb = finder.blobs()[teams[c.t].blob];
    const Blob& mb = finder.blobs()[marks[c.m].blob];
    const RobotId rid{tb.color == ColorClass::kYellow ? TeamColor::kYellow : TeamColor::kBlue,
                      IdOf(mb.color)};
    RobotDetection& d = (*out)[RobotIndex(rid)];
    if (d.found) continue;
    used_t[c.t] = used_m[c.m] = true;
    (*used)[teams[c.t].blob] = (*used)[marks[c.m].blob] = true;
    d.found = true;
    d.id = rid;
    d.px = 0.5 * (tb.centroid + mb.centroid);
    const Vec2 a = teams[c.t].w, b = marks[c.m].w;
    // Centre of the top = midpoint of the patches; heading = team -> ID patch.
    d.pose = {0.5 * (a.x + b.x), 0.5 * (a.y + b.y), WrapAngle(std::atan2(b.y - a.y, b.x - a.x))};
    ++added;
  }
  return added;
}

std::array<RobotDetection, kNumRobots> RobotDetector::Detect(
    BlobFinder* finder, const std::array<RobotDetection, kNumRobots>& last) const {
  std::array<RobotDetection, kNumRobots> out;
  for (int i = 0; i < kNumRobots; ++i) out[i].id = RobotAt(i);
  const double patch_step_full =
      config_.patch_seed_fraction * config_.patch_size_m * scale_.min_px_per_m();
  // Growing stops at four times the largest patch the search area can show.
  const auto max_area_in = [&](const cv::Rect& area) {
    const double side = config_.patch_size_m * scale_.MaxPxPerM(area);
    return static_cast<int>(std::min(4.0 * config_.patch_max_area * side * side + 400.0, 1e9));
  };
  std::vector<int> ids;
  std::array<cv::Rect, kNumRobots> windows{};
  std::vector<bool> used;  // blobs taken by a robot this frame
  if (config_.use_windows) {
    for (int i = 0; i < kNumRobots; ++i) {
      if (!last[i].found) continue;
      windows[i] = WindowAt(last[i].pose);
      if (windows[i].empty()) continue;
      const int max_area = max_area_in(windows[i]);
      const double step = config_.patch_seed_fraction * config_.patch_size_m *
                          scale_.PxPerM(0.5 * (windows[i].tl() + windows[i].br()));
      for (int b : finder->Find(windows[i], step, kPatchMask, max_area)) {
        if (std::find(ids.begin(), ids.end(), b) == ids.end()) ids.push_back(b);
      }
    }
    Pair(*finder, ids, &used, &out);
  }
  const bool missing =
      std::any_of(out.begin(), out.end(), [](const RobotDetection& d) { return !d.found; });
  if (missing) {
    std::array<bool, kNumRobots> before{};
    for (int i = 0; i < kNumRobots; ++i) before[i] = out[i].found;
    const cv::Rect full({0, 0}, calib_.image_size());
    finder->Find(full, patch_step_full, kPatchMask, max_area_in(full));
    std::vector<int> all;
    for (int b = 0; b < static_cast<int>(finder->blobs().size()); ++b) {
      if (kPatchMask & ClassBit(finder->blobs()[b].color)) all.push_back(b);
    }
    // Patches of robots found in their windows stay theirs.
    Pair(*finder, all, &used, &out);
    for (int i = 0; i < kNumRobots; ++i) out[i].fallback = out[i].found && !before[i];
  }
  for (int i = 0; i < kNumRobots; ++i) out[i].window = windows[i];
  return out;
}

}  // namespace sb::vision
