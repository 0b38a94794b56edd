#include "vision/ball_detector.h"

#include "common/pattern.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

#include "common/angle.h"

namespace sb::vision {

BallDetector::BallDetector(const VisionConfig& config, const Calibration& calibration)
    : config_(config),
      calib_(calibration),
      scale_(calibration, config.ball.radius_m),
      ball_class_(config.colors.Require(kBallClass, "ball detector")) {}

double BallDetector::RadiusPx(const cv::Point2d& px) const {
  return config_.ball.radius_m * scale_.PxPerM(px);
}

double BallDetector::WindowSidePx(const cv::Point2d& px) const {
  // Eq. (3): h = 2 r_ball + 2 v_ball^max T, both in pixels at the ball's place.
  const double s = scale_.PxPerM(px);
  return 2.0 * config_.ball.radius_m * s + 2.0 * config_.ball_vmax_mps * s * config_.period_s;
}

cv::Rect BallDetector::WindowAt(const cv::Point2d& px) const {
  const cv::Size size = calib_.image_size();
  const double h = WindowSidePx(px);
  // A prediction far off the image (or NaN) has no window; the corners are clamped
  // in floating point before the cast, which would be undefined beyond int's range.
  const double x0 = std::floor(px.x - 0.5 * h), y0 = std::floor(px.y - 0.5 * h);
  const double x1 = x0 + std::ceil(h) + 1.0, y1 = y0 + std::ceil(h) + 1.0;
  if (!(x1 > 0.0 && y1 > 0.0 && x0 < size.width && y0 < size.height)) return {};
  const auto clamp = [](double v, int hi) {
    return static_cast<int>(std::clamp(v, 0.0, 1.0 * hi));
  };
  const int l = clamp(x0, size.width), t = clamp(y0, size.height);
  return cv::Rect(l, t, clamp(x1, size.width) - l, clamp(y1, size.height) - t);
}

bool BallDetector::IsBallLike(const Blob& b) const {
  if (b.capped) return false;
  const double s = scale_.PxPerM(b.centroid);
  const double r = config_.ball.radius_m * s;
  const double blur = config_.ball_vmax_mps * config_.exposure_s * s;  // streak length, px
  const double disc = kPi * r * r;
  if (b.area < config_.ball_min_area * disc) return false;
  if (b.area > config_.ball_max_area * (disc + 2.0 * r * blur)) return false;
  // A disc has axis variance r^2/4; a blur streak of length L adds L^2/12 along it.
  const double minor = std::sqrt(b.var_minor), major = std::sqrt(b.var_major);
  if (minor < config_.ball_min_axis * r) return false;
  if (minor > 0.75 * r) return false;
  if (major > 1.4 * std::sqrt(0.25 * r * r + blur * blur / 12.0)) return false;
  return true;
}

std::optional<int> BallDetector::Select(const BlobFinder& finder, const std::vector<int>& ids,
                                        std::optional<cv::Point2d> centre) const {
  std::optional<int> best;
  double best_score = 1e300;
  for (int id : ids) {
    const Blob& b = finder.blobs()[id];
    if (b.color != ball_class_ || !IsBallLike(b)) continue;
    const double r = RadiusPx(b.centroid);
    double score = std::abs(std::log(b.area / (kPi * r * r)));
    if (centre) score += 0.5 * cv::norm(b.centroid - *centre) / (0.5 * WindowSidePx(*centre));
    if (score < best_score) {
      best_score = score;
      best = id;
    }
  }
  return best;
}

cv::Point2d BallDetector::FitVisibleArc(const std::vector<cv::Point2f>& boundary, cv::Point2d start,
                                        double r) const {
  // Robust fit of |p - c| = r: a boundary point well inside the circle lies on
  // the occluder's edge and costs a capped amount; a point outside the circle
  // is impossible for the true centre and costs a lot. A coarse grid around
  // the centroid finds the basin (the centroid itself is pulled towards the
  // visible part), Gauss-Newton on the inliers polishes it.
  constexpr double kInside = 1.0;  // px: farther inside = occluding edge
  auto cost = [&](const cv::Point2d& c) {
    double sum = 0;
    for (const cv::Point2f& p : boundary) {
      const double dx = p.x - c.x, dy = p.y - c.y;
      const double e = std::sqrt(dx * dx + dy * dy) - r;
      sum += e > 0 ? 4.0 * e * e : std::min(e * e, kInside * kInside);
    }
    return sum;
  };
  cv::Point2d best = start;
  double best_cost = cost(start);
  // Coarse 1 px grid over the reach, then a 0.25 px grid around its best.
  auto search = [&](cv::Point2d centre, double reach, double step) {
    for (double dy = -reach; dy <= reach + 1e-9; dy += step) {
      for (double dx = -reach; dx <= reach + 1e-9; dx += step) {
        const cv::Point2d c = centre + cv::Point2d(dx, dy);
        const double k = cost(c);
        if (k < best_cost) {
          best_cost = k;
          best = c;
        }
      }
    }
  };
  search(start, std::ceil(0.9 * r), 1.0);
  search(best, 1.0, 0.25);
  const double step = 0.25;
  cv::Point2d c = best;
  for (int it = 0; it < 10; ++it) {
    double a00 = 0, a01 = 0, a11 = 0, b0 = 0, b1 = 0;
    int used = 0;
    for (const cv::Point2f& p : boundary) {
      const double dx = p.x - c.x, dy = p.y - c.y;
      const double d = std::sqrt(dx * dx + dy * dy);
      if (d < 1e-9) continue;
      const double e = d - r;
      if (e < -kInside) continue;
      const double ux = dx / d, uy = dy / d;
      a00 += ux * ux;
      a01 += ux * uy;
      a11 += uy * uy;
      b0 += e * ux;
      b1 += e * uy;
      ++used;
    }
    const double det = a00 * a11 - a01 * a01;
    if (used < 5 || det < 1e-6 * used * used) break;
    const cv::Point2d delta((a11 * b0 - a01 * b1) / det, (-a01 * b0 + a00 * b1) / det);
    if (cv::norm(delta) > step) break;  // left the basin the grid found: keep the grid point
    c += delta;
    if (cv::norm(delta) < 1e-4) break;
  }
  return cost(c) <= best_cost ? c : best;
}

BallDetection BallDetector::Finish(const BlobFinder& finder, int index) const {
  const Blob& b = finder.blobs()[index];
  BallDetection d;
  d.found = true;
  d.px = b.centroid;
  d.area_px = b.area;
  const double r = RadiusPx(b.centroid);
  const double r_boundary = r + config_.ball_edge_offset_px;
  // Area of an unhidden ball: pixels whose centres lie within r_boundary + 0.5.
  const double usual_area = kPi * std::pow(r_boundary + 0.5, 2);
  if (b.area < config_.ball_occluded_area * usual_area) {
    // Partly hidden (a robot in front of it, the image edge): the centroid
    // is pulled towards the visible part, so fit the visible arc instead.
    const std::vector<cv::Point2f> boundary = finder.Boundary(index);
    if (boundary.size() >= 8) {
      cv::Point2f mc;
      float mr = 0;
      cv::minEnclosingCircle(boundary, mc, mr);
      // A blob wider than the ball is blurred or merged, not hidden: keep the centroid.
      if (mr < r_boundary + 1.5) d.px = FitVisibleArc(boundary, b.centroid, r_boundary);
    }
  }
  d.world = calib_.ImageToWorld(d.px, config_.ball.radius_m);
  return d;
}

BallDetection BallDetector::Detect(BlobFinder* finder, std::optional<cv::Point2d> centre) const {
  // Region growing stops at four times the largest ball the search area can show:
  // the scale where the blob may be, not at pixel (0, 0).
  const auto max_area_in = [&](const cv::Rect& area) {
    const double r = config_.ball.radius_m * scale_.MaxPxPerM(area);
    return static_cast<int>(
        std::min(4.0 * config_.ball_max_area * kPi * (r + 1.0) * (r + 1.0) + 400.0, 1e9));
  };
  cv::Rect dynamic;
  if (centre && config_.use_windows) {
    // Step 2: the window around the predicted position; step 3: r/4 seeds.
    dynamic = WindowAt(*centre);
  }
  if (!dynamic.empty()) {
    const int max_area = max_area_in(dynamic);
    const std::vector<int> ids = finder->Find(
        dynamic, config_.seed_step_fraction * RadiusPx(*centre), ClassBit(ball_class_), max_area);
    if (const std::optional<int> best = Select(*finder, ids, centre)) {
      BallDetection d = Finish(*finder, *best);
      d.window = dynamic;
      d.dynamic_window = dynamic;
      return d;
    }
  }
  // Lost, first frame, or kicked out of the window: the whole image.
  const cv::Rect full({0, 0}, calib_.image_size());
  const int max_area = max_area_in(full);
  const double step = config_.seed_step_fraction * config_.ball.radius_m * scale_.min_px_per_m();
  const std::vector<int> ids = finder->Find(full, step, ClassBit(ball_class_), max_area);
  BallDetection d;
  // A prediction with no window (far off the image) says nothing about which blob is
  // the ball; its distance would swamp every score.
  const bool no_window = centre && config_.use_windows && dynamic.empty();
  const std::optional<cv::Point2d> prior = no_window ? std::nullopt : centre;
  if (const std::optional<int> best = Select(*finder, ids, prior)) d = Finish(*finder, *best);
  d.window = full;
  d.dynamic_window = dynamic;
  d.fallback = true;
  return d;
}

}  // namespace sb::vision
