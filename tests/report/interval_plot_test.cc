#include "report/interval_plot.h"

#include <gtest/gtest.h>

namespace sb::report {
namespace {

int NonWhite(const cv::Mat& img, cv::Rect r) {
  int n = 0;
  for (int y = r.y; y < r.y + r.height; ++y) {
    for (int x = r.x; x < r.x + r.width; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      if (p[0] < 200 || p[1] < 200 || p[2] < 200) ++n;
    }
  }
  return n;
}

TEST(IntervalPlotTest, DrawsEachSeriesWhereItsValuesAre) {
  IntervalSeries low{"low", {{0, 0.2, 0.1, 0.3}, {10, 0.2, 0.1, 0.3}}};
  IntervalSeries high{"high", {{0, 2.0, 1.8, 2.2}, {10, 2.0, 1.8, 2.2}}};
  const cv::Mat img = DrawIntervalPlot({low, high}, "x", "y");
  ASSERT_EQ(img.size(), cv::Size(640, 420));
  // Plot area: x 70..620, y 40..360; ymax = 2.2 * 1.1. The high series near the top,
  // the low one near the bottom, nothing in between at mid-height.
  const auto Y = [](double y) { return 360 - static_cast<int>(320 * y / (2.2 * 1.1)); };
  EXPECT_GT(NonWhite(img, {300, Y(2.0) - 3, 100, 6}), 50);
  EXPECT_GT(NonWhite(img, {300, Y(0.2) - 3, 100, 6}), 50);
  EXPECT_EQ(NonWhite(img, {300, Y(1.1) - 3, 100, 6}), 0);
}

}  // namespace
}  // namespace sb::report
