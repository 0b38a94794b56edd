#include "report/ecdf_plot.h"

#include <gtest/gtest.h>

namespace sb::report {
namespace {

// Plot area: x 60..620 for 0..x_max, y 360 (0 %) .. 40 (100 %).
bool Coloured(const cv::Mat& img, int x, int y) {
  const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
  return p[0] < 200 || p[1] < 200 || p[2] < 200;
}

// The second series' colour (BGR 200, 60, 0) within a few pixels of (x, y).
bool LateNear(const cv::Mat& img, int x, int y) {
  for (int dy = -3; dy <= 3; ++dy) {
    const cv::Vec3b p = img.at<cv::Vec3b>(y + dy, x);
    if (p[0] > 150 && p[2] < 60) return true;
  }
  return false;
}

TEST(EcdfPlotTest, EachCurveRisesWhereItsSampleIs) {
  // Early: all done by 2 s; late: half done at 6 s, the rest never (at the limit 8).
  const cv::Mat img =
      DrawEcdfPlot({{"early", {1.0, 1.5, 2.0}, false}, {"late", {6.0, 8.0}, true}}, "t", 8.0);
  ASSERT_EQ(img.size(), cv::Size(640, 420));
  const auto X = [](double x) { return 60 + static_cast<int>(560 * x / 8.0); };
  EXPECT_TRUE(Coloured(img, X(4.0), 40));   // early: at 100 % by then
  EXPECT_TRUE(LateNear(img, X(6.5), 200));  // late: at 50 % after 6 s (dashed)
  EXPECT_TRUE(LateNear(img, X(7.0), 200) || LateNear(img, X(7.2), 200));
  EXPECT_FALSE(LateNear(img, X(7.0), 43));   // and never at 100 %
  EXPECT_FALSE(Coloured(img, X(3.0), 200));  // nobody at 50 % at 3 s
}

}  // namespace
}  // namespace sb::report
