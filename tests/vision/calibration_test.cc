#include "vision/calibration.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <cstdio>

#include "common/field.h"
#include "tests/vision/synthetic.h"

namespace sb::vision {
namespace {

using testing::Landmarks;
using testing::TrueCamera;

// World points over the pitch at a given height, with their exact pixels.
std::vector<PointPair> Probe(const Calibration& cam, double z) {
  std::vector<PointPair> out;
  for (double x = -0.72; x <= 0.72; x += 0.08) {
    for (double y = -0.62; y <= 0.62; y += 0.08) {
      const cv::Point2d q = cam.WorldToImage({x, y, z});
      out.push_back({q.x, q.y, x, y, z});
    }
  }
  return out;
}

TEST(CalibrationTest, CameraProjectionMatchesOpenCv) {
  const Calibration cam = TrueCamera(2.0, 7.0, -0.08, 0.02);
  const CalibrationParams& p = cam.params();
  const cv::Matx33d k(p.camera_matrix[0], 0, p.camera_matrix[2], 0, p.camera_matrix[1],
                      p.camera_matrix[3], 0, 0, 1);
  const std::vector<cv::Point3d> w = {
      {0, 0, 0}, {0.7, 0.6, 0}, {-0.7, 0.2, 0.075}, {0.3, -0.6, 0.05}};
  std::vector<cv::Point2d> q;
  cv::projectPoints(w, p.rvec, p.tvec, k,
                    std::vector<double>{p.distortion[0], p.distortion[1], 0, 0}, q);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const cv::Point2d mine = cam.WorldToImage({w[i].x, w[i].y, w[i].z});
    EXPECT_NEAR(mine.x, q[i].x, 1e-9);
    EXPECT_NEAR(mine.y, q[i].y, 1e-9);
  }
}

TEST(CalibrationTest, CameraImageToWorldInvertsProjectionAtEveryHeight) {
  const Calibration cam = TrueCamera(2.0, 10.0, -0.1, 0.03);
  for (double z : {0.0, 0.02135, 0.075}) {
    for (const PointPair& p : Probe(cam, z)) {
      const Vec2 w = cam.ImageToWorld({p.u, p.v}, z);
      EXPECT_NEAR(w.x, p.x, 1e-9);
      EXPECT_NEAR(w.y, p.y, 1e-9);
    }
  }
}

TEST(CalibrationTest, AllModelsExactForStraightDownUndistortedCamera) {
  // Looking straight down without distortion, image -> floor is a similarity:
  // every model fits it exactly.
  const Calibration truth = TrueCamera(2.0, 0.0, 0.0, 0.0);
  const std::vector<PointPair> pts = Landmarks(truth, FieldGeometry{});
  for (CalibModel m : {CalibModel::kBilinear, CalibModel::kHomography, CalibModel::kCamera}) {
    const Calibration c = Calibration::Fit(pts, m, {640, 480});
    EXPECT_LT(c.rms_mm(), 0.01) << ChoiceName(m);
    EXPECT_LT(c.RmsMm(Probe(truth, 0.0)), 0.02) << ChoiceName(m);
  }
}

TEST(CalibrationTest, CameraModelRecoversTiltDistortionAndHeights) {
  const Calibration truth = TrueCamera(2.0, 8.0, -0.12, 0.04);
  const std::vector<PointPair> pts = Landmarks(truth, FieldGeometry{});
  ASSERT_GE(pts.size(), 30u);
  const Calibration cam = Calibration::Fit(pts, CalibModel::kCamera, {640, 480});
  EXPECT_TRUE(cam.handles_height());
  EXPECT_LT(cam.rms_mm(), 0.05);
  // Held-out points at the ball-centre and robot-top heights.
  EXPECT_LT(cam.RmsMm(Probe(truth, 0.02135)), 0.1);
  EXPECT_LT(cam.RmsMm(Probe(truth, 0.075)), 0.2);
  EXPECT_NEAR(cam.params().distortion[0], -0.12, 0.01);
}

TEST(CalibrationTest, FloorModelsShowTheirLimits) {
  // Under tilt and distortion the bilinear map has a residual; neither floor
  // model can map an object at its own height (parallax), the camera model can.
  const Calibration truth = TrueCamera(2.0, 8.0, -0.12, 0.04);
  const std::vector<PointPair> pts = Landmarks(truth, FieldGeometry{});
  const Calibration bil = Calibration::Fit(pts, CalibModel::kBilinear, {640, 480});
  const Calibration hom = Calibration::Fit(pts, CalibModel::kHomography, {640, 480});
  const Calibration cam = Calibration::Fit(pts, CalibModel::kCamera, {640, 480});
  const auto robot_tops = Probe(truth, 0.075);
  std::printf("fit RMS mm: bilinear %.2f homography %.2f camera %.3f\n", bil.rms_mm(), hom.rms_mm(),
              cam.rms_mm());
  std::printf("robot-top (75 mm) RMS mm: bilinear %.1f homography %.1f camera %.3f\n",
              bil.RmsMm(robot_tops), hom.RmsMm(robot_tops), cam.RmsMm(robot_tops));
  EXPECT_GT(bil.rms_mm(), 0.5);
  EXPECT_GT(hom.rms_mm(), 0.5);  // a homography cannot bend for the lens either
  EXPECT_GT(bil.RmsMm(robot_tops), 10.0);
  EXPECT_GT(hom.RmsMm(robot_tops), 10.0);
  EXPECT_LT(cam.RmsMm(robot_tops), 0.2);
}

TEST(CalibrationTest, HomographyExactUnderTiltWithoutDistortion) {
  const Calibration truth = TrueCamera(2.0, 12.0, 0.0, 0.0);
  const std::vector<PointPair> pts = Landmarks(truth, FieldGeometry{});
  const Calibration hom = Calibration::Fit(pts, CalibModel::kHomography, {640, 480});
  const Calibration bil = Calibration::Fit(pts, CalibModel::kBilinear, {640, 480});
  EXPECT_LT(hom.RmsMm(Probe(truth, 0.0)), 0.01);
  EXPECT_GT(bil.RmsMm(Probe(truth, 0.0)), 1.0);  // tilt is projective, not bilinear
}

TEST(CalibrationTest, WorldToImageInvertsEachModel) {
  const Calibration truth = TrueCamera(2.0, 5.0, -0.05, 0.0);
  const std::vector<PointPair> pts = Landmarks(truth, FieldGeometry{});
  for (CalibModel m : {CalibModel::kBilinear, CalibModel::kHomography, CalibModel::kCamera}) {
    const Calibration c = Calibration::Fit(pts, m, {640, 480});
    for (const cv::Point2d px :
         {cv::Point2d(100, 80), cv::Point2d(320, 240), cv::Point2d(600, 400)}) {
      const Vec2 w = c.ImageToWorld(px, 0.0);
      const cv::Point2d back = c.WorldToImage({w.x, w.y, 0.0});
      EXPECT_NEAR(back.x, px.x, 1e-6) << ChoiceName(m);
      EXPECT_NEAR(back.y, px.y, 1e-6) << ChoiceName(m);
    }
  }
}

TEST(CalibrationTest, FromParamsRoundTripsAndRejectsBadParams) {
  const Calibration truth = TrueCamera(2.0, 5.0, -0.05, 0.0);
  const std::vector<PointPair> pts = Landmarks(truth, FieldGeometry{});
  const Calibration c = Calibration::Fit(pts, CalibModel::kCamera, {640, 480});
  const Calibration d = Calibration::FromParams(c.params());
  const Vec2 a = c.ImageToWorld({123.4, 321.5}, 0.02), b = d.ImageToWorld({123.4, 321.5}, 0.02);
  EXPECT_EQ(a, b);
  CalibrationParams bad = c.params();
  bad.tvec.pop_back();
  EXPECT_THROW(Calibration::FromParams(bad), std::invalid_argument);
  bad = c.params();
  bad.image_size = {0, 480};
  EXPECT_THROW(Calibration::FromParams(bad), std::invalid_argument);
  CalibrationParams hom;
  hom.model = CalibModel::kHomography;
  hom.homography = {1, 0, 0, 0, 1, 0, 0, 0, NAN};
  EXPECT_THROW(Calibration::FromParams(hom), std::invalid_argument);
}

// The rank of the bilinear design matrix is checked (cv::solve alone never fails).
TEST(CalibrationTest, BilinearFitRefusesPointsThatLeaveACoefficientOpen) {
  std::vector<PointPair> line, column, grid;
  for (int k = 0; k < 8; ++k) {
    line.push_back({50.0 + 60 * k, 40.0 + 45 * k, -0.7 + 0.2 * k, -0.6 + 0.17 * k});  // v = a + b u
    column.push_back({320.0, 30.0 + 50 * k, 0.0, -0.6 + 0.17 * k});                   // u constant
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      grid.push_back({100.0 + 200 * i, 80.0 + 160 * j, -0.6 + 0.6 * i, 0.5 - 0.5 * j});
  }
  for (const auto* pts : {&line, &column}) {
    for (const CalibModel m :
         {CalibModel::kBilinear, CalibModel::kHomography, CalibModel::kCamera}) {
      try {
        Calibration::Fit(*pts, m, {640, 480});
        FAIL() << "degenerate points accepted by " << ChoiceName(m);
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("collinear"), std::string::npos) << e.what();
      }
    }
  }
  // Points that span the image yet leave a bilinear coefficient open: all but one on
  // the row v = 100, so 1, u, v and uv satisfy one linear relation on every point
  // (rank 3 of 4); only the rank check catches this.
  std::vector<PointPair> ruled;
  for (int k = 0; k < 6; ++k) {
    const double u = 100.0 + 80 * k;
    ruled.push_back({u, 100.0, -0.6 + 0.2 * k, 0.4});
    ruled.push_back({u, 100.0, -0.6 + 0.2 * k, 0.4});  // each twice: still rank 2 in v
  }
  ruled.push_back({300.0, 300.0, 0.0, -0.3});  // one point off the line: v takes two values
  try {
    Calibration::Fit(ruled, CalibModel::kBilinear, {640, 480});
    FAIL() << "rank-deficient bilinear design accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bilinear fit is degenerate"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(Calibration::Fit(grid, CalibModel::kBilinear, {640, 480}));
}

TEST(CalibrationTest, FitRejectsTooFewOrNonFinitePoints) {
  std::vector<PointPair> three = {{0, 0, 0, 0}, {1, 0, 1, 0}, {0, 1, 0, 1}};
  EXPECT_THROW(Calibration::Fit(three, CalibModel::kBilinear, {640, 480}), std::invalid_argument);
  EXPECT_THROW(Calibration::Fit(three, CalibModel::kHomography, {640, 480}), std::invalid_argument);
  EXPECT_THROW(Calibration::Fit(three, CalibModel::kCamera, {640, 480}), std::invalid_argument);
  std::vector<PointPair> nan = Landmarks(TrueCamera(), FieldGeometry{});
  nan[3].u = NAN;
  EXPECT_THROW(Calibration::Fit(nan, CalibModel::kHomography, {640, 480}), std::invalid_argument);
  EXPECT_THROW(ParseChoice<CalibModel>("affine", "model"), std::invalid_argument);
  EXPECT_EQ(ParseChoice<CalibModel>("camera", "model"), CalibModel::kCamera);
}

}  // namespace
}  // namespace sb::vision
