#include "report/trajectory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "io/yaml_util.h"

namespace sb::report {
namespace {

TEST(FieldViewTest, MapsCentreAndCornersConsistently) {
  const FieldGeometry f;
  const FieldView v;
  const cv::Size s = v.ImageSize(f);
  const cv::Point2d c = v.ToPixel(f, {0, 0});
  EXPECT_NEAR(c.x, 0.5 * s.width, 1.0);
  EXPECT_NEAR(c.y, 0.5 * s.height, 1.0);
  const cv::Point2d tr = v.ToPixel(f, {f.HalfLength(), f.HalfWidth()});
  EXPECT_NEAR(tr.x - c.x, f.HalfLength() * v.px_per_m, 1e-9);
  EXPECT_NEAR(c.y - tr.y, f.HalfWidth() * v.px_per_m, 1e-9);  // +y is up in the picture
}

TEST(OrbitPlotTest, DrawsOrbitsBallAndGoalsAndWritesFiles) {
  const FieldGeometry f;
  TrajectoryRecorder rec;
  WorldState w;
  for (int k = 0; k < 50; ++k) {
    w.tick = 35 * k;
    w.robots[0].pose = {-0.5 + 0.01 * k, 0.2, 0.0};
    w.ball.pos = {0.01 * k, -0.1};
    FrameInfo info;
    info.truth = &w;
    info.time_s = 0.035 * k;
    info.ball_predicted = {0.01 * k + 0.01, -0.1};
    rec.OnFrame(info);
  }
  rec.OnGoal(1.5, TeamColor::kYellow, {0.76, 0.0});
  ASSERT_EQ(rec.samples().size(), 50u);
  const cv::Mat img = DrawOrbitPlot(rec, f, RobotParams{}, BallParams{}, "test");
  const FieldView v;
  ASSERT_EQ(img.size(), v.ImageSize(f));
  // The ball path pixel is orange-ish, the orbit of yellow 0 is yellow-ish.
  const cv::Vec3b ball = img.at<cv::Vec3b>(v.ToPixel(f, {0.2, -0.1}));
  EXPECT_GT(ball[2], 200);
  EXPECT_LT(ball[0], 60);
  const cv::Vec3b orbit = img.at<cv::Vec3b>(v.ToPixel(f, {-0.4, 0.2}));
  EXPECT_GT(orbit[1], 150);
  EXPECT_GT(orbit[2], 150);
  const auto dir = std::filesystem::temp_directory_path() / "sb_traj_test";
  std::filesystem::create_directories(dir);
  const std::string png = (dir / "orbit.png").string(), csv = (dir / "log.csv").string();
  io::WriteImage(png, img);
  EXPECT_EQ(cv::imread(png).size(), img.size());
  WriteTrajectoryCsv(csv, rec);
  std::ifstream in(csv);
  int lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  EXPECT_EQ(lines, 51);
  EXPECT_THROW(io::WriteImage((dir / "x.unknownext").string(), img), io::ConfigError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sb::report
