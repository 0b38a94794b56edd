#include "report/forest_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace sb::report {

cv::Mat DrawForestPlot(const std::vector<ForestRow>& rows, const std::string& x_label,
                       const std::string& title) {
  if (rows.empty()) throw std::invalid_argument("forest plot: no rows");
  double lo = 0.0, hi = 0.0;  // the axis always shows 0, the line of no effect
  for (const ForestRow& r : rows) {
    if (!std::isfinite(r.mean) || !std::isfinite(r.lo) || !std::isfinite(r.hi)) {
      throw std::invalid_argument("forest plot: row '" + r.label + "' is not finite");
    }
    lo = std::min({lo, r.lo, r.mean});
    hi = std::max({hi, r.hi, r.mean});
  }
  const double pad = 0.08 * std::max(hi - lo, 1e-6);
  lo -= pad;
  hi += pad;
  const int row_h = 26, left = 300, right = 30, top = 50, bottom = 60;
  const int w = 900, h = top + bottom + row_h * static_cast<int>(rows.size());
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto X = [&](double x) {
    return left + static_cast<int>((w - left - right) * (x - lo) / (hi - lo));
  };
  const cv::Scalar black(0, 0, 0), grey(170, 170, 170), blue(200, 90, 20);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(img, title, {12, 28}, font, 0.6, black, 1, cv::LINE_AA);
  // Axis with about six ticks, and the zero line.
  const int axis_y = h - bottom + 8;
  cv::line(img, {left, axis_y}, {w - right, axis_y}, black, 1);
  const double span = hi - lo, raw = span / 6.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / mag < 2 ? 2 * mag : raw / mag < 5 ? 5 * mag : 10 * mag;
  for (double t = std::ceil(lo / step) * step; t <= hi; t += step) {
    cv::line(img, {X(t), axis_y}, {X(t), axis_y + 5}, black, 1);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::abs(t) < 1e-12 ? 0.0 : t);
    cv::putText(img, buf, {X(t) - 12, axis_y + 20}, font, 0.4, black, 1, cv::LINE_AA);
  }
  cv::line(img, {X(0.0), top - 10}, {X(0.0), axis_y}, grey, 1);
  cv::putText(img, x_label, {left, h - 12}, font, 0.5, black, 1, cv::LINE_AA);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ForestRow& r = rows[i];
    const int y = top + row_h * static_cast<int>(i) + row_h / 2;
    cv::putText(img, r.interval ? r.label : r.label + " (n too small)", {12, y + 5}, font, 0.45,
                black, 1, cv::LINE_AA);
    if (r.interval) {
      const bool clear = r.lo > 0.0 || r.hi < 0.0;  // the interval excludes no effect
      const int thick = clear ? 3 : 1;
      cv::line(img, {X(r.lo), y}, {X(r.hi), y}, blue, thick, cv::LINE_AA);
      cv::line(img, {X(r.lo), y - 5}, {X(r.lo), y + 5}, blue, 1, cv::LINE_AA);
      cv::line(img, {X(r.hi), y - 5}, {X(r.hi), y + 5}, blue, 1, cv::LINE_AA);
    }
    cv::rectangle(img, {X(r.mean) - 4, y - 4}, {X(r.mean) + 4, y + 4}, black, cv::FILLED);
  }
  return img;
}

}  // namespace sb::report
