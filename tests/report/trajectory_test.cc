#include "report/trajectory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "io/yaml_util.h"
#include "report/labels.h"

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
  std::vector<cv::Rect> boxes;
  const cv::Mat img =
      DrawOrbitPlot(rec, f, RobotParams{}, BallParams{}, "test", 0.0, 1e300, &boxes);
  EXPECT_FALSE(AnyOverlap(boxes));
  EXPECT_GE(boxes.size(), 8u);  // title, five legend entries, the robot's id, the goal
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

// Every pair of boxes, for a readable failure.
std::string Overlaps(const std::vector<cv::Rect>& b) {
  std::string out;
  for (std::size_t i = 0; i < b.size(); ++i) {
    for (std::size_t j = i + 1; j < b.size(); ++j) {
      if ((b[i] & b[j]).area() > 0) {
        out += std::to_string(i) + " & " + std::to_string(j) + "; ";
      }
    }
  }
  return out;
}

TEST(TextLayerTest, LabelsAtOneAnchorAllGoElsewhereWithoutOverlapping) {
  cv::Mat img(200, 300, CV_8UC3, cv::Scalar(0, 0, 0));
  TextLayer text(cv::Rect(0, 0, img.cols, img.rows));
  text.Reserve(cv::Rect(140, 90, 20, 20));
  int placed = 0;
  for (int k = 0; k < 20; ++k) {
    const auto box = text.Near(img, "G" + std::to_string(k) + " 12.3s", {150, 100}, TextStyle{});
    if (!box) continue;
    ++placed;
    EXPECT_EQ(*box & cv::Rect(0, 0, img.cols, img.rows), *box) << "inside the picture";
    EXPECT_EQ((*box & cv::Rect(140, 90, 20, 20)).area(), 0) << "off the reserved box";
  }
  EXPECT_EQ(placed, 20);  // 300 x 200 px hold 20 labels of 80 x 18 px
  EXPECT_FALSE(AnyOverlap(text.boxes())) << Overlaps(text.boxes());
  // The same texts drawn where they were asked (what putText alone does) overlap.
  std::vector<cv::Rect> naive;
  for (int k = 0; k < 3; ++k) naive.push_back(TextBox("G1 12.3s", {156, 94 - 4 * k}, TextStyle{}));
  EXPECT_TRUE(AnyOverlap(naive));
}

// A 60 s match whose goals come close together (seconds apart, at the same post).
TrajectoryRecorder CrowdedMatch(int goals) {
  TrajectoryRecorder rec;
  WorldState w;
  for (int k = 0; k * 35 <= 60000; ++k) {
    w.tick = 35 * k;
    const double t = 0.035 * k;
    for (int i = 0; i < kNumRobots; ++i) {
      w.robots[i].active = true;
      w.robots[i].pose = {-0.6 + 0.2 * i + 0.05 * std::sin(t), 0.1 * std::cos(t + i), t};
    }
    w.ball.pos = {0.7 * std::sin(0.3 * t), 0.5 * std::cos(0.2 * t)};
    FrameInfo info;
    info.truth = &w;
    info.time_s = t;
    info.ball_predicted = w.ball.pos;
    rec.OnFrame(info);
  }
  for (int g = 0; g < goals; ++g) {
    rec.OnGoal(30.0 + 1.5 * g, g % 2 ? TeamColor::kBlue : TeamColor::kYellow, {0.76, 0.01 * g});
    rec.OnRestart(30.0 + 1.5 * g, true);
  }
  return rec;
}

TEST(OrbitPlotTest, GoalsCloseTogetherGetLabelsThatNeverOverlap) {
  const FieldGeometry f;
  const TrajectoryRecorder rec = CrowdedMatch(8);
  std::vector<cv::Rect> boxes;
  const cv::Mat one =
      DrawOrbitPlot(rec, f, RobotParams{}, BallParams{}, "crowded", 25.0, 45.0, &boxes);
  EXPECT_FALSE(AnyOverlap(boxes)) << Overlaps(boxes);
  EXPECT_GE(boxes.size(), 1u + 5u + 8u) << "title, legend and all eight goal labels";
  // Nearly on top of one another, the goal labels with putText at fixed offsets did overlap.
  boxes.clear();
  const cv::Mat all = DrawMatchPlot(rec, f, RobotParams{}, BallParams{}, "crowded", &boxes);
  EXPECT_FALSE(AnyOverlap(boxes)) << Overlaps(boxes);
  for (const cv::Rect& b : boxes) EXPECT_EQ(b & cv::Rect(0, 0, all.cols, all.rows), b);
  // Occupancy map and six goal panels (of eight goals): 4 x 2 panels of 250 px/m.
  FieldView v;
  v.px_per_m = 250.0;
  EXPECT_EQ(all.cols, 4 * v.ImageSize(f).width);
  EXPECT_GT(all.rows, 2 * v.ImageSize(f).height);
}

TEST(OrbitPlotTest, MatchPlotShowsTheBallsOccupancyAndEachGoalsBuildUp) {
  const FieldGeometry f;
  TrajectoryRecorder rec;
  WorldState w;
  // 20 s parked at (0.41, 0.31), then 20 s rolling along y = -0.3 to a goal at 40 s.
  for (int k = 0; k * 35 <= 40000; ++k) {
    w.tick = 35 * k;
    const double t = 0.035 * k;
    w.ball.pos = t < 20.0 ? Vec2{0.41, 0.31} : Vec2{-0.7 + 0.07 * (t - 20.0), -0.3};
    FrameInfo info;
    info.truth = &w;
    info.time_s = t;
    info.ball_predicted = w.ball.pos;
    rec.OnFrame(info);
  }
  rec.OnGoal(40.0, TeamColor::kYellow, {0.76, -0.3});
  std::vector<cv::Rect> boxes;
  const cv::Mat img = DrawMatchPlot(rec, f, RobotParams{}, BallParams{}, "t", &boxes);
  EXPECT_FALSE(AnyOverlap(boxes)) << Overlaps(boxes);
  FieldView v;
  v.px_per_m = 250.0;
  const cv::Size panel = v.ImageSize(f);
  ASSERT_EQ(img.cols, 2 * panel.width);  // occupancy + one goal panel
  // Occupancy (left panel, below the 34 px title bar): the parked cell is bright
  // (the top of the inferno map), a cell the ball never visited is the plain carpet.
  const auto at = [&](int panel_k, Vec2 p) {
    const cv::Point2d q = v.ToPixel(f, p);
    return img.at<cv::Vec3b>(static_cast<int>(q.y) + 34,
                             static_cast<int>(q.x) + panel_k * panel.width);
  };
  const cv::Vec3b parked = at(0, {0.41, 0.31}), empty = at(0, {-0.3, 0.4});
  EXPECT_GT(parked[1] + parked[2], 350) << "bright yellow-white";
  EXPECT_LT(empty[0] + empty[1] + empty[2], 100) << "dark carpet";
  // The goal panel shows the build-up (20 s before the goal): the rolling path is
  // drawn there, the parked position (before the window) is not.
  const cv::Vec3b path = at(1, {0.0, -0.3}), before = at(1, {0.41, 0.31});
  EXPECT_GT(path[2], 150) << "the ball's path (orange)";
  EXPECT_LT(before[2], 100) << "not drawn: before the window";
}

}  // namespace
}  // namespace sb::report
