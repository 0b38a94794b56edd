#include "vision/scale_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/vision/synthetic.h"

namespace sb::vision {
namespace {

// A homography image -> floor at 400 px/m whose horizon (w = v - 20 = 0) runs
// through the centres of the top row of cells: no scale exists there.
Calibration HorizonInImage() {
  CalibrationParams p;
  p.model = CalibModel::kHomography;
  p.image_size = {640, 480};
  p.homography = {0.0025, 0, -0.8, 0, -0.0025, 0.6, 0, 1, -20};
  return Calibration::FromParams(p);
}

TEST(ScaleMapTest, RefusesACalibrationWithNoScaleSomewhere) {
  try {
    ScaleMap m(HorizonInImage(), 0.0);
    FAIL() << "a map with no scale on its top row was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no usable image scale"), std::string::npos);
  }
}

TEST(ScaleMapTest, MatchesTheProjectionAndClampsAnyPixel) {
  const Calibration cam = testing::TrueCamera(2.0, 8.0);
  const ScaleMap m(cam, 0.0);
  // Independent truth: two exact projections 1 cm apart at the image centre's floor point.
  const Vec2 w = cam.ImageToWorld({320, 240}, 0.0);
  const double want =
      cv::norm(cam.WorldToImage({w.x + 0.01, w.y, 0.0}) - cam.WorldToImage({w.x, w.y, 0.0})) / 0.01;
  EXPECT_NEAR(m.PxPerM({320, 240}), want, 0.05 * want);
  // Pixels off the image (even NaN or 1e300) take the nearest edge cell.
  EXPECT_EQ(m.PxPerM({1e300, 1e300}), m.PxPerM({639, 479}));
  EXPECT_EQ(m.PxPerM({-1e300, std::nan("")}), m.PxPerM({0, 0}));
  // The tilted camera sees the near side larger: the largest scale is not at (0, 0).
  EXPECT_GT(m.MaxPxPerM({}), m.PxPerM({0, 0}));
  EXPECT_EQ(m.MaxPxPerM(cv::Rect(300, 220, 10, 10)), m.PxPerM({305, 225}));
  EXPECT_GE(m.MaxPxPerM({}), m.MaxPxPerM(cv::Rect(0, 0, 320, 240)));
}

}  // namespace
}  // namespace sb::vision
