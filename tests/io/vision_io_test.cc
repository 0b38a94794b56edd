#include "io/vision_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/field.h"
#include "tests/vision/synthetic.h"

namespace sb::io {
namespace {

class VisionIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("sb_vision_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  std::filesystem::path dir_;
};

TEST_F(VisionIoTest, CalibrationRoundTripsForEveryModel) {
  const vision::Calibration truth = vision::testing::TrueCamera(2.0, 6.0, -0.08, 0.01);
  const auto pts = vision::testing::Landmarks(truth, FieldGeometry{});
  for (vision::CalibModel m : {vision::CalibModel::kBilinear, vision::CalibModel::kHomography,
                               vision::CalibModel::kCamera}) {
    const vision::Calibration c = vision::Calibration::Fit(pts, m, {640, 480});
    const std::string path = (dir_ / "calib.yaml").string();
    SaveCalibration(path, c);
    const vision::Calibration d = LoadCalibration(path);
    EXPECT_EQ(d.model(), m);
    EXPECT_EQ(d.image_size(), cv::Size(640, 480));
    EXPECT_DOUBLE_EQ(d.rms_mm(), c.rms_mm());
    for (const cv::Point2d px : {cv::Point2d(10.5, 20.25), cv::Point2d(320, 240)}) {
      const Vec2 a = c.ImageToWorld(px, 0.075), b = d.ImageToWorld(px, 0.075);
      EXPECT_DOUBLE_EQ(a.x, b.x);
      EXPECT_DOUBLE_EQ(a.y, b.y);
    }
  }
}

TEST_F(VisionIoTest, BadCalibrationFilesNameFileAndKey) {
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    const std::string p = Write("bad.yaml", text);
    try {
      LoadCalibration(p);
      FAIL() << "no error for: " << text;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
  };
  expect_error("model: affine\nimage_size: [640, 480]\n", "model");
  expect_error("model: homography\nimage_size: [640, 480]\nhomography: [1, 0, 0]\n", "homography");
  expect_error(
      "model: homography\nimage_size: [640, 480]\nhomography: [1,0,0,0,1,0,0,0,1]\n"
      "extra: 3\n",
      "extra");
  expect_error("model: camera\nimage_size: [640]\n", "image_size");
  expect_error(
      "model: camera\nimage_size: [640, 480]\ncamera_matrix: [-1, 1, 320, 240]\n"
      "distortion: [0, 0]\nrvec: [0, 0, 0]\ntvec: [0, 0, 2]\n",
      "camera_matrix");
  EXPECT_THROW(LoadCalibration((dir_ / "missing.yaml").string()), ConfigError);
}

TEST_F(VisionIoTest, ShippedColorFileEqualsTheDefaults) {
  const vision::ColorClasses c =
      LoadColorClasses(std::string(SB_SOURCE_DIR) + "/config/colors.yaml");
  EXPECT_EQ(c, vision::ColorClasses{});
  // And the writer's text reads back to the same classes.
  const std::string p = Write("c.yaml", ColorClassesToYaml(c));
  EXPECT_EQ(LoadColorClasses(p), c);
}

TEST_F(VisionIoTest, ColorFileOverridesAndErrors) {
  const vision::ColorClasses c =
      LoadColorClasses(Write("c.yaml", "ball: {h: [5, 22]}\nred: {s: [100, 255]}\n"));
  const vision::HsvRange& ball = c.Get("ball")->ranges[0];
  EXPECT_EQ(ball.h_min, 5);
  EXPECT_EQ(ball.h_max, 22);
  EXPECT_EQ(ball.s_min, vision::ColorClasses{}.Get("ball")->ranges[0].s_min);
  EXPECT_EQ(c.Get("red")->ranges[0].s_min, 100);
  // A new class needs all three channels; a list is a union of complete boxes.
  EXPECT_THROW(LoadColorClasses(Write("d.yaml", "orange: {h: [5, 22]}\n")), ConfigError);
  const vision::ColorClasses added = LoadColorClasses(
      Write("d2.yaml",
            "teal: {h: [84, 96], s: [60, 140], v: [60, 255]}\n"
            "red: [{h: [175, 180], s: [150, 255], v: [60, 255]}, {h: [0, 3], s: [150, 255], "
            "v: [60, 255]}]\n"));
  ASSERT_NE(added.Get("teal"), nullptr);
  EXPECT_EQ(added.Find("teal"), static_cast<int>(vision::ColorClasses{}.classes.size()) + 1);
  EXPECT_EQ(added.Get("red")->ranges.size(), 2u);
  EXPECT_EQ(LoadColorClasses(Write("d3.yaml", ColorClassesToYaml(added))), added);
  EXPECT_THROW(LoadColorClasses(Write("d4.yaml", "Teal: {h: [1, 2], s: [1, 2], v: [1, 2]}\n")),
               ConfigError);
  EXPECT_THROW(LoadColorClasses(Write("d5.yaml", "red: []\n")), ConfigError);
  // A sample-trained class: RGB in the file, BGR in memory, written back equal.
  const vision::ColorClasses sampled = LoadColorClasses(
      Write("d6.yaml", "purple: {samples: [[200, 40, 120], [190, 35, 110]], max_angle_deg: 5}\n"));
  ASSERT_NE(sampled.Get("purple"), nullptr);
  EXPECT_EQ(sampled.Get("purple")->model.samples.at(0), cv::Vec3b(120, 40, 200));
  EXPECT_EQ(sampled.Get("purple")->model.max_angle_deg, 5);
  EXPECT_EQ(LoadColorClasses(Write("d7.yaml", ColorClassesToYaml(sampled))), sampled);
  EXPECT_THROW(LoadColorClasses(Write("d8.yaml", "purple: {samples: [[300, 0, 0]]}\n")),
               ConfigError);
  EXPECT_THROW(LoadColorClasses(Write("e.yaml", "ball: {h: [5, 222]}\n")), ConfigError);
  EXPECT_THROW(LoadColorClasses(Write("f.yaml", "ball: {s: [200, 100]}\n")), ConfigError);
  EXPECT_THROW(LoadColorClasses(Write("g.yaml", "ball: {hue: [1, 2]}\n")), ConfigError);
}

TEST_F(VisionIoTest, PointFileRoundTripAndErrors) {
  PointFile f;
  f.image_size = cv::Size(640, 480);
  f.points = {{1.5, 2.5, 0.1, 0.2, 0.0}, {100, 200, -0.3, 0.4, 0.05}};
  const std::string p = (dir_ / "pts.yaml").string();
  SavePointFile(p, f);
  const PointFile g = LoadPointFile(p);
  ASSERT_EQ(g.points.size(), 2u);
  EXPECT_EQ(g.image_size, f.image_size);
  EXPECT_DOUBLE_EQ(g.points[1].z, 0.05);
  EXPECT_DOUBLE_EQ(g.points[0].u, 1.5);
  const PointFile h = LoadPointFile(Write("h.yaml", "points: [{u: 1, v: 2, x: 0.1, y: 0.2}]\n"));
  EXPECT_FALSE(h.image_size);
  EXPECT_DOUBLE_EQ(h.points[0].z, 0.0);
  EXPECT_THROW(LoadPointFile(Write("i.yaml", "points: [{u: 1, v: 2, x: 0.1}]\n")), ConfigError);
  EXPECT_THROW(LoadPointFile(Write("j.yaml", "points: []\n")), ConfigError);
  EXPECT_THROW(LoadPointFile(Write("k.yaml", "points: [{u: 1, v: 2, x: 0.1, y: 1, w: 3}]\n")),
               ConfigError);
  EXPECT_THROW(LoadPointFile(Write("l.yaml", "points: [{u: .nan, v: 2, x: 0.1, y: 1}]\n")),
               ConfigError);
}

// Expects ConfigError whose message contains every one of `parts`.
void ExpectError(const std::string& path, const std::vector<std::string>& parts) {
  try {
    LoadPointFile(path);
    ADD_FAILURE() << path << " was accepted";
  } catch (const ConfigError& e) {
    for (const std::string& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }
}

TEST_F(VisionIoTest, PointFileNamedLandmarks) {
  const PointFile f =
      LoadPointFile(Write("n.yaml",
                          "points:\n"
                          "  - {name: field_corner_top_left, u: 10, v: 20}\n"
                          "  - {name: goal_post_bottom_right_wall_top, u: 30, v: 40}\n"
                          "  - {u: 50, v: 60, x: 0.1, y: -0.2}\n"));
  ASSERT_EQ(f.points.size(), 3u);
  EXPECT_DOUBLE_EQ(f.points[0].x, -0.75);
  EXPECT_DOUBLE_EQ(f.points[0].y, 0.65);
  EXPECT_DOUBLE_EQ(f.points[0].z, 0.0);
  EXPECT_DOUBLE_EQ(f.points[0].u, 10);
  EXPECT_DOUBLE_EQ(f.points[1].x, 0.75);
  EXPECT_DOUBLE_EQ(f.points[1].y, -0.20);
  EXPECT_DOUBLE_EQ(f.points[1].z, 0.05);
  EXPECT_DOUBLE_EQ(f.points[2].y, -0.2);
  // Names resolve on the field given (a bigger pitch moves the corner).
  FieldGeometry big;
  big.length_m = 2.2;
  EXPECT_DOUBLE_EQ(LoadPointFile((dir_ / "n.yaml").string(), big).points[0].x, -1.1);

  ExpectError(Write("u.yaml",
                    "points:\n  - {u: 1, v: 2, x: 0, y: 0}\n"
                    "  - {name: goal_post_top_lft, u: 1, v: 2}\n"),
              {"u.yaml:3", "points[1].name", "goal_post_top_lft", "goal_post_top_left"});
  ExpectError(Write("a.yaml", "points:\n  - {name: centre_spot, u: 1, v: 2, x: 0.1}\n"),
              {"a.yaml:2", "points[0].x", "named landmark"});
  ExpectError(Write("b.yaml", "points:\n  - {name: centre_spot, u: 1, v: 2, z: 0}\n"),
              {"b.yaml:2", "points[0].z"});
  ExpectError(Write("c.yaml", "points:\n  - {name: centre_spot, v: 2}\n"),
              {"c.yaml:2", "points[0].u", "missing"});
}

}  // namespace
}  // namespace sb::io
