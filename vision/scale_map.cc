#include "vision/scale_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sb::vision {

ScaleMap::ScaleMap(const Calibration& calib, double height_m, int cells_x, int cells_y)
    : size_(calib.image_size()), cx_(cells_x), cy_(cells_y) {
  scale_.resize(static_cast<std::size_t>(cx_) * cy_);
  min_ = std::numeric_limits<double>::infinity();
  constexpr double kStep = 0.01;  // 1 cm probe
  for (int j = 0; j < cy_; ++j) {
    for (int i = 0; i < cx_; ++i) {
      const cv::Point2d px((i + 0.5) * size_.width / cx_, (j + 0.5) * size_.height / cy_);
      const Vec2 w = calib.ImageToWorld(px, height_m);
      const cv::Point2d p0 = calib.WorldToImage({w.x, w.y, height_m});
      const cv::Point2d p1 = calib.WorldToImage({w.x + kStep, w.y, height_m});
      const cv::Point2d p2 = calib.WorldToImage({w.x, w.y + kStep, height_m});
      const double s = 0.5 * (cv::norm(p1 - p0) + cv::norm(p2 - p0)) / kStep;
      // A made-up scale would size every window and blob wrongly without a word.
      if (!std::isfinite(s) || s <= 0 || s > 1e6) {
        throw std::invalid_argument("calibration gives no usable image scale near pixel (" +
                                    std::to_string(static_cast<int>(px.x)) + ", " +
                                    std::to_string(static_cast<int>(px.y)) + ")");
      }
      scale_[static_cast<std::size_t>(j) * cx_ + i] = s;
      min_ = std::min(min_, s);
    }
  }
}

namespace {

// Cell index of coordinate x (pixels) over `extent` pixels and `cells` cells; clamped
// in floating point first, since casting a huge or NaN double to int is undefined.
int CellOf(double x, int extent, int cells) {
  const double c = x * cells / extent;
  if (!(c >= 0.0)) return 0;  // also NaN
  if (c >= cells - 1) return cells - 1;
  return static_cast<int>(c);
}

}  // namespace

double ScaleMap::PxPerM(const cv::Point2d& px) const {
  const int i = CellOf(px.x, size_.width, cx_);
  const int j = CellOf(px.y, size_.height, cy_);
  return scale_[static_cast<std::size_t>(j) * cx_ + i];
}

double ScaleMap::MaxPxPerM(const cv::Rect& r) const {
  int i0 = 0, i1 = cx_ - 1, j0 = 0, j1 = cy_ - 1;
  if (!r.empty()) {
    i0 = CellOf(r.x, size_.width, cx_);
    i1 = CellOf(static_cast<double>(r.x) + r.width - 1, size_.width, cx_);
    j0 = CellOf(r.y, size_.height, cy_);
    j1 = CellOf(static_cast<double>(r.y) + r.height - 1, size_.height, cy_);
  }
  double best = 0.0;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i)
      best = std::max(best, scale_[static_cast<std::size_t>(j) * cx_ + i]);
  }
  return best;
}

}  // namespace sb::vision
