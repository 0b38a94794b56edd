#pragma once
// Helpers shared by the camera tests: clean configs, empty worlds, colour blobs.

#include <cmath>
#include <functional>

#include <opencv2/core.hpp>

#include "common/world_state.h"
#include "sim/camera/renderer.h"

namespace sb::camera::testing {

/// Default camera with every imperfection off.
inline CameraConfig CleanConfig() {
  CameraConfig c;
  c.imperfections = Imperfections{};
  c.imperfections.noise_sigma = 0;
  c.imperfections.vignetting = 0;
  c.imperfections.flicker = 0;
  c.imperfections.exposure_s = 0;
  c.imperfections.drop_rate = 0;
  return c;
}

/// A world with every robot off the pitch and the ball at (x, y).
inline WorldState BallOnly(double x, double y) {
  WorldState s;
  for (auto& r : s.robots) r.active = false;
  s.ball.pos = {x, y};
  return s;
}

/// Centroid and pixel count of the pixels where `pred` holds.
struct Blob {
  cv::Point2d centroid;
  int count = 0;
  cv::Rect box;
};

inline Blob FindBlob(const cv::Mat& bgr, const std::function<bool(const cv::Vec3b&)>& pred) {
  Blob b;
  double su = 0, sv = 0;
  int u0 = bgr.cols, v0 = bgr.rows, u1 = -1, v1 = -1;
  for (int v = 0; v < bgr.rows; ++v) {
    for (int u = 0; u < bgr.cols; ++u) {
      if (!pred(bgr.at<cv::Vec3b>(v, u))) continue;
      su += u;
      sv += v;
      ++b.count;
      u0 = std::min(u0, u);
      v0 = std::min(v0, v);
      u1 = std::max(u1, u);
      v1 = std::max(v1, v);
    }
  }
  if (b.count > 0) {
    b.centroid = {su / b.count, sv / b.count};
    b.box = cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
  }
  return b;
}

/// Coverage-weighted centroid of pixels whose colour is `want` scaled by a
/// factor in (0, 1] (anti-aliased edges over the black floor count in part).
/// Only pixels inside `roi` are looked at.
inline cv::Point2d WeightedCentroid(const cv::Mat& bgr, const cv::Vec3b& want, cv::Rect roi,
                                    double* mass) {
  roi &= cv::Rect(0, 0, bgr.cols, bgr.rows);
  const double ww = static_cast<double>(want[0]) * want[0] +
                    static_cast<double>(want[1]) * want[1] + static_cast<double>(want[2]) * want[2];
  double su = 0, sv = 0, sw = 0;
  for (int v = roi.y; v < roi.y + roi.height; ++v) {
    for (int u = roi.x; u < roi.x + roi.width; ++u) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(v, u);
      const double s = (static_cast<double>(p[0]) * want[0] + static_cast<double>(p[1]) * want[1] +
                        static_cast<double>(p[2]) * want[2]) /
                       ww;
      if (s < 0.05) continue;
      double res = 0;
      for (int c = 0; c < 3; ++c) res += std::pow(p[c] - s * want[c], 2);
      if (std::sqrt(res) > 12.0) continue;  // another colour
      su += s * u;
      sv += s * v;
      sw += s;
    }
  }
  *mass = sw;
  return sw > 0 ? cv::Point2d(su / sw, sv / sw) : cv::Point2d();
}

/// Orange (the ball, any shade): red dominant, some green, little blue.
inline bool IsOrange(const cv::Vec3b& p) {
  return p[2] > 40 && p[2] > 1.5 * p[1] && p[1] > 0.25 * p[2] && p[0] < 0.3 * p[2];
}

}  // namespace sb::camera::testing
