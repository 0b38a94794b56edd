#include "report/ecdf_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace sb::report {

cv::Mat DrawEcdfPlot(const std::vector<EcdfSeries>& series, const std::string& x_label,
                     double x_max) {
  const int w = 640, h = 420, l = 60, r = 20, t = 40, b = 60;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  if (!(x_max > 0)) x_max = 1.0;
  auto X = [&](double x) {
    return l + static_cast<int>((w - l - r) * std::clamp(x / x_max, 0.0, 1.0));
  };
  auto Y = [&](double y) { return h - b - static_cast<int>((h - t - b) * y); };
  const cv::Scalar black(0, 0, 0), grid(225, 225, 225);
  for (int k = 0; k <= 10; ++k) {
    cv::line(img, {l, Y(k / 10.0)}, {w - r, Y(k / 10.0)}, grid, 1);
    if (k % 2 == 0) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%d%%", 10 * k);
      cv::putText(img, buf, {8, Y(k / 10.0) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1,
                  cv::LINE_AA);
    }
  }
  for (int k = 0; k <= 8; ++k) {
    const double x = x_max * k / 8;
    char buf[16];
    std::snprintf(buf, sizeof buf, "%g", x);
    cv::putText(img, buf, {X(x) - 8, h - b + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1,
                cv::LINE_AA);
  }
  cv::line(img, {l, h - b}, {w - r, h - b}, black, 1);
  cv::line(img, {l, h - b}, {l, t}, black, 1);
  cv::putText(img, x_label, {w / 2 - 80, h - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1,
              cv::LINE_AA);
  cv::putText(img, "share of trials done", {l, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1,
              cv::LINE_AA);
  const cv::Scalar cols[] = {cv::Scalar(0, 140, 230), cv::Scalar(200, 60, 0),
                             cv::Scalar(40, 160, 40), cv::Scalar(160, 40, 160)};
  for (std::size_t k = 0; k < series.size(); ++k) {
    std::vector<double> v = series[k].values;
    std::sort(v.begin(), v.end());
    const cv::Scalar& col = cols[k % 4];
    const double n = static_cast<double>(v.size());
    std::vector<cv::Point> pts = {{X(0), Y(0)}};
    for (std::size_t i = 0; i < v.size() && v[i] < x_max; ++i) {
      pts.emplace_back(X(v[i]), pts.back().y);
      pts.emplace_back(X(v[i]), Y((i + 1) / n));
    }
    pts.emplace_back(X(x_max), pts.back().y);
    // Dashed: 6 pixels on, 6 off, along the whole curve (the steps are short).
    double phase = 0.0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      if (!series[k].dashed) {
        cv::line(img, pts[i - 1], pts[i], col, 2, cv::LINE_AA);
        continue;
      }
      const cv::Point2d a = pts[i - 1], d = cv::Point2d(pts[i]) - a;
      const double len = std::hypot(d.x, d.y);
      for (double s = 0; s < len;) {
        const double in_cycle = std::fmod(phase + s, 12.0);
        const double e = std::min(len, s + (in_cycle < 6.0 ? 6.0 - in_cycle : 12.0 - in_cycle));
        if (in_cycle < 6.0)
          cv::line(img, a + d * (s / len), a + d * (e / len), col, 2, cv::LINE_AA);
        s = e;
      }
      phase += len;
    }
    // Legend in the lower right, where the curves (near 100 % by then) leave room.
    const int ly = h - b - 16 - 18 * static_cast<int>(series.size() - 1 - k);
    cv::line(img, {w - 230, ly - 4}, {w - 205, ly - 4}, col, 2, cv::LINE_AA);
    cv::putText(img, series[k].label, {w - 200, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.45, col, 1,
                cv::LINE_AA);
  }
  return img;
}

}  // namespace sb::report
