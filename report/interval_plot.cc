#include "report/interval_plot.h"

#include <algorithm>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace sb::report {

cv::Mat DrawIntervalPlot(const std::vector<IntervalSeries>& series, const std::string& x_label,
                         const std::string& y_label) {
  const int w = 640, h = 420, l = 70, r = 20, t = 40, b = 60;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double xmax = 0, ymax = 0.5;
  for (const auto& s : series) {
    for (const auto& p : s.points) {
      xmax = std::max(xmax, p.x);
      ymax = std::max({ymax, p.interval ? p.hi : p.mean, p.mean});
    }
  }
  if (xmax <= 0) xmax = 1;
  ymax *= 1.1;
  auto X = [&](double x) { return l + static_cast<int>((w - l - r) * x / xmax); };
  auto Y = [&](double y) { return h - b - static_cast<int>((h - t - b) * y / ymax); };
  const cv::Scalar black(0, 0, 0);
  cv::line(img, {l, h - b}, {w - r, h - b}, black, 1);
  cv::line(img, {l, h - b}, {l, t}, black, 1);
  for (int k = 0; k <= 5; ++k) {
    const double y = ymax * k / 5;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", y);
    cv::putText(img, buf, {8, Y(y) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
  }
  if (!series.empty()) {
    for (const auto& p : series.front().points) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", p.x);
      cv::putText(img, buf, {X(p.x) - 8, h - b + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1,
                  cv::LINE_AA);
    }
  }
  cv::putText(img, x_label, {w / 2 - 80, h - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1,
              cv::LINE_AA);
  cv::putText(img, y_label, {l, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  const cv::Scalar cols[] = {cv::Scalar(0, 140, 230), cv::Scalar(200, 60, 0),
                             cv::Scalar(40, 160, 40), cv::Scalar(160, 40, 160)};
  bool bars_missing = false;
  for (const auto& s : series) {
    for (const auto& p : s.points) bars_missing = bars_missing || !p.interval;
  }
  if (bars_missing) {
    cv::putText(img, "no bar: n too small", {w - 220, h - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                black, 1, cv::LINE_AA);
  }
  const int n = static_cast<int>(series.size());
  for (int k = 0; k < n; ++k) {
    const cv::Scalar& col = cols[k % 4];
    // Series side by side around each x so their bars do not hide each other.
    const int dx = 6 * k - 3 * (n - 1);
    std::vector<cv::Point> line;
    for (const auto& p : series[k].points) {
      const int x = X(p.x) + dx;
      if (p.interval) cv::line(img, {x, Y(p.lo)}, {x, Y(p.hi)}, col, 1, cv::LINE_AA);
      line.emplace_back(x, Y(p.mean));
      cv::circle(img, line.back(), 4, col, -1, cv::LINE_AA);
    }
    cv::polylines(img, line, false, col, 2, cv::LINE_AA);
    cv::putText(img, series[k].label, {w - 220, t + 20 * k + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                col, 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace sb::report
