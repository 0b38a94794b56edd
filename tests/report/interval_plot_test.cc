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

TEST(IntervalPlotTest, APointWithoutAnIntervalHasNoBar) {
  // One series at y = 1 with a bar to 2 at x = 0, the other point with no interval
  // (n too small) and a bar that would reach 2 if drawn. ymax = 2 * 1.1.
  const auto Y = [](double y) { return 360 - static_cast<int>(320 * y / (2.0 * 1.1)); };
  IntervalSeries s{"s", {{0, 1.0, 0.0, 2.0, true}, {10, 1.0, 0.0, 2.0, false}}};
  const cv::Mat img = DrawIntervalPlot({s}, "x", "y");
  // x = 0 sits at 70, x = 10 at 620 (the series is alone: no offset). Above the point, at
  // y = 1.6, the first bar is drawn and the second is not.
  EXPECT_GT(NonWhite(img, {68, Y(1.6) - 3, 5, 6}), 0);
  EXPECT_EQ(NonWhite(img, {616, Y(1.6) - 3, 9, 6}), 0);
  EXPECT_GT(NonWhite(img, {612, Y(1.0) - 3, 16, 6}), 0);  // the point itself
}

}  // namespace
}  // namespace sb::report
