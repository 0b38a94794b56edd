#include "vision/scale_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
      double s = 0.5 * (cv::norm(p1 - p0) + cv::norm(p2 - p0)) / kStep;
      if (!std::isfinite(s) || s <= 0) s = 1.0;
      scale_[static_cast<std::size_t>(j) * cx_ + i] = s;
      min_ = std::min(min_, s);
    }
  }
}

double ScaleMap::PxPerM(const cv::Point2d& px) const {
  const int i = std::clamp(static_cast<int>(px.x * cx_ / size_.width), 0, cx_ - 1);
  const int j = std::clamp(static_cast<int>(px.y * cy_ / size_.height), 0, cy_ - 1);
  return scale_[static_cast<std::size_t>(j) * cx_ + i];
}

}  // namespace sb::vision
