// End-to-end: `soccerbench calibrate` and `soccerbench detect` on files made
// from the synthetic camera (exact ground truth).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/vision_io.h"
#include "tests/cli_fixture.h"
#include "tests/csv_table.h"
#include "tests/vision/synthetic.h"

namespace sb::vision {
namespace {

namespace fs = std::filesystem;

using CliTest = sb::clitest::CliFixture;

TEST_F(CliTest, CalibrateThenDetectASequence) {
  const Calibration truth = testing::TrueCamera(2.0, 5.0, -0.06, 0.0);
  io::PointFile pf;
  pf.points = testing::Landmarks(truth, FieldGeometry{});
  io::SavePointFile(P("points.yaml"), pf);
  std::string out, err;
  ASSERT_EQ(Run("calibrate --points " + P("points.yaml") +
                    " --model camera --image-size 640x480 "
                    "--out " +
                    P("calib.yaml"),
                &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("residual RMS"), std::string::npos) << out;
  EXPECT_EQ(io::LoadCalibration(P("calib.yaml")).model(), CalibModel::kCamera);

  // Three frames of a rolling ball and one robot; a missing file in between.
  std::vector<Vec2> balls;
  std::string images;
  for (int k = 0; k < 3; ++k) {
    const Vec2 ball{-0.2 + 0.05 * k, 0.1};
    balls.push_back(ball);
    const cv::Mat img =
        testing::Draw(truth, {ball, {{RobotId{TeamColor::kBlue, 1}, Pose2{0.3, -0.2, 1.0}}}, {}});
    const std::string name = P("f" + std::to_string(k) + ".png");
    ASSERT_TRUE(cv::imwrite(name, img));
    images += " " + name;
    if (k == 0) images += " " + P("missing.png");
  }
  const int rc = Run("detect --calib " + P("calib.yaml") + " --json --overlay " + P("ov") + images,
                     &out, &err);
  EXPECT_EQ(rc, 2);  // the missing image
  EXPECT_NE(err.find("missing.png"), std::string::npos) << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  ASSERT_EQ(j.size(), 4u);
  int k = 0;
  for (const auto& e : j) {
    if (e.contains("error")) {
      EXPECT_TRUE(e["ball"].is_null());
      continue;
    }
    ASSERT_FALSE(e["ball"].is_null());
    EXPECT_NEAR(e["ball"]["x"].get<double>(), balls[k].x, 0.002);
    EXPECT_NEAR(e["ball"]["y"].get<double>(), balls[k].y, 0.002);
    ASSERT_EQ(e["robots"].size(), 1u);
    EXPECT_EQ(e["robots"][0]["team"], "blue");
    EXPECT_EQ(e["robots"][0]["id"], 1);
    EXPECT_NEAR(e["robots"][0]["theta"].get<double>(), 1.0, 0.03);
    ++k;
  }
  EXPECT_EQ(k, 3);
  EXPECT_TRUE(fs::exists(P("ov/f2.png")));
}

// `colors` learns the ball from 25 pixels of a half-lit frame; `detect` then finds
// the ball with the learned file. Sampling one patch as two classes is warned about.
TEST_F(CliTest, ColorsLearnsFromSamplesAndWarnsAboutOverlaps) {
  const Calibration truth = testing::TrueCamera(2.0, 5.0, -0.06, 0.0);
  io::SaveCalibration(P("calib.yaml"), truth);
  const Vec2 ball{0.1, 0.1};
  cv::Mat img = testing::Draw(truth, {ball, {}, {}});
  img = img * 0.5;  // half the light
  ASSERT_TRUE(cv::imwrite(P("f.png"), img));
  const cv::Point2d c = truth.WorldToImage({ball.x, ball.y, BallParams{}.radius_m});
  const int u = static_cast<int>(std::lround(c.x)) - 2, v = static_cast<int>(std::lround(c.y)) - 2;
  std::ofstream(P("s.yaml")) << "ball: [{rect: [" << u << ", " << v << ", 5, 5]}]\n";
  std::string out, err;
  ASSERT_EQ(Run("colors --image " + P("f.png") + " --samples " + P("s.yaml") + " --out " +
                    P("c.yaml") + " --json",
                &out, &err),
            0)
      << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  ASSERT_EQ(j["classes"].size(), 1u);
  EXPECT_EQ(j["classes"][0]["name"], "ball");
  EXPECT_EQ(j["classes"][0]["pixels"], 25);
  EXPECT_EQ(j["classes"][0]["span_px"], nlohmann::json::array({5, 5}));
  EXPECT_DOUBLE_EQ(j["classes"][0]["as_self"].get<double>(), 1.0);
  EXPECT_EQ(j["warnings"], 0);  // well sampled: no sampling warning
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
  const ColorClasses learned = io::LoadColorClasses(P("c.yaml"));
  EXPECT_NE(learned.Get("ball")->ranges[0], ColorClasses{}.Get("ball")->ranges[0]);
  EXPECT_EQ(learned.classes.size(), ColorClasses{}.classes.size());  // the others kept
  ASSERT_EQ(Run("detect --calib " + P("calib.yaml") + " --colors " + P("c.yaml") + " --json " +
                    P("f.png"),
                &out, &err),
            0)
      << err;
  const nlohmann::json d = nlohmann::json::parse(out);
  ASSERT_FALSE(d[0]["ball"].is_null());
  EXPECT_NEAR(d[0]["ball"]["x"].get<double>(), ball.x, 0.002);
  EXPECT_NEAR(d[0]["ball"]["y"].get<double>(), ball.y, 0.002);

  // The same samples as a sample-trained class: the file holds them, detect still works.
  ASSERT_EQ(Run("colors --model samples --image " + P("f.png") + " --samples " + P("s.yaml") +
                    " --out " + P("c3.yaml"),
                &out, &err),
            0)
      << err;
  const ColorClasses sampled = io::LoadColorClasses(P("c3.yaml"));
  EXPECT_TRUE(sampled.Get("ball")->ranges.empty());
  EXPECT_FALSE(sampled.Get("ball")->model.samples.empty());
  ASSERT_EQ(Run("detect --calib " + P("calib.yaml") + " --colors " + P("c3.yaml") + " --json " +
                    P("f.png"),
                &out, &err),
            0)
      << err;
  const nlohmann::json d3 = nlohmann::json::parse(out);
  ASSERT_FALSE(d3[0]["ball"].is_null());
  EXPECT_NEAR(d3[0]["ball"]["x"].get<double>(), ball.x, 0.002);

  std::ofstream(P("s2.yaml")) << "ball: [{rect: [" << u << ", " << v << ", 5, 5]}]\n"
                              << "teal: [{rect: [" << u << ", " << v << ", 5, 5]}]\n";
  ASSERT_EQ(
      Run("colors --image " + P("f.png") + " --samples " + P("s2.yaml") + " --out " + P("c2.yaml"),
          &out, &err),
      0)
      << err;
  EXPECT_NE(err.find("classes 'ball' and 'teal' overlap"), std::string::npos) << err;
  EXPECT_NE(err.find("only 0 of 25 'teal' samples classify as 'teal' (most others: 'ball')"),
            std::string::npos)
      << err;
}

// Too few samples, or samples on one line or spot, are warned about (the learned box
// would not hold the colour's spread); the file is still written.
TEST_F(CliTest, ColorsWarnsAboutFewOrNarrowSamples) {
  cv::Mat img(48, 64, CV_8UC3, cv::Scalar(0, 120, 250));  // orange everywhere
  ASSERT_TRUE(cv::imwrite(P("f.png"), img));
  std::ofstream(P("s.yaml"))
      << "ball: [{rect: [10, 10, 3, 3]}]\n"                      // 9 px, 3 x 3
      << "yellow: [{rect: [10, 20, 30, 1]}]\n"                   // 30 px, 30 x 1
      << "blue: [[5, 5], [5, 30], {rect: [5, 6, 2, 20]}]\n"      // 42 px, 2 x 26
      << "red: [[40, 40], [45, 44], {rect: [40, 30, 5, 5]}]\n";  // 27, 6 x 15
  std::string out, err;
  ASSERT_EQ(Run("colors --image " + P("f.png") + " --samples " + P("s.yaml") + " --out " +
                    P("c.yaml") + " --json --min-self 0",
                &out, &err),
            0)
      << err;
  EXPECT_NE(err.find("warning: only 9 'ball' samples (fewer than 20)"), std::string::npos) << err;
  EXPECT_EQ(err.find("'ball' samples span"), std::string::npos) << err;  // 3 x 3 is enough
  EXPECT_NE(err.find("warning: the 'yellow' samples span 30 x 1 px (less than 3 px across)"),
            std::string::npos)
      << err;
  EXPECT_EQ(err.find("only 30 'yellow'"), std::string::npos) << err;
  EXPECT_NE(err.find("warning: the 'blue' samples span 2 x 26 px"), std::string::npos) << err;
  EXPECT_EQ(err.find("the 'red' samples span"), std::string::npos) << err;  // well sampled
  EXPECT_EQ(err.find("only 27 'red' samples"), std::string::npos) << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["classes"][3]["span_px"], nlohmann::json::array({6, 15}));
  EXPECT_TRUE(std::filesystem::exists(P("c.yaml")));
}

TEST_F(CliTest, BadInputsExitTwoNamingTheFile) {
  std::string out, err;
  std::ofstream(P("bad.yaml")) << "model: camera\nimage_size: [640, 480]\n";
  EXPECT_EQ(Run("detect --calib " + P("bad.yaml") + " x.png", &out, &err), 2);
  EXPECT_NE(err.find("bad.yaml"), std::string::npos) << err;
  std::ofstream(P("pts.yaml")) << "points: [{u: 1, v: 2, x: 0, y: 0}]\n";
  EXPECT_EQ(Run("calibrate --points " + P("pts.yaml") + " --model homography --out " + P("c.yaml"),
                &out, &err),
            2);
  EXPECT_FALSE(fs::exists(P("c.yaml")));
  EXPECT_EQ(Run("calibrate --points " + P("nope.yaml") + " --model camera --out " + P("c.yaml"),
                &out, &err),
            2);
  EXPECT_NE(err.find("nope.yaml"), std::string::npos) << err;
}

TEST_F(CliTest, CalibrateListsTheLandmarks) {
  std::string out, err;
  ASSERT_EQ(Run("calibrate --list-landmarks", &out, &err), 0) << err;
  std::istringstream lines(out);
  std::map<std::string, std::array<double, 3>> table;
  std::string name;
  std::array<double, 3> p{};
  while (lines >> name >> p[0] >> p[1] >> p[2]) table[name] = p;
  EXPECT_EQ(table.size(), 61u);
  EXPECT_EQ(table["goal_post_top_left_wall_top"], (std::array<double, 3>{-0.75, 0.2, 0.05}));
  EXPECT_EQ(table["free_ball_bottom_right"], (std::array<double, 3>{0.375, -0.4, 0.0}));
  EXPECT_EQ(Run("calibrate --list-landmarks --points " + P("p.yaml"), &out, &err), 2);
  EXPECT_NE(err.find("--list-landmarks excludes --points"), std::string::npos) << err;
  EXPECT_EQ(Run("calibrate --model camera --out " + P("c.yaml"), &out, &err), 2);
  EXPECT_NE(err.find("--points is required"), std::string::npos) << err;
}

// A rolling ball hidden for 5 frames: the CSV's predicted ball follows it through the
// gap and, back in view, it is found in the predictor's window (a window on its last
// detection would have missed it: it moved 26 cm).
TEST_F(CliTest, VideoGlobTracksThroughAGapWithThePredictor) {
  const Calibration truth = testing::TrueCamera(2.0, 0.0, 0.0, 0.0);
  io::SaveCalibration(P("calib.yaml"), truth);
  const double period = 0.035, speed = 1.5;
  auto ball_at = [&](int k) { return Vec2{-0.5 + speed * period * k, 0.1}; };
  const Pose2 robot{0.3, -0.2, 1.0};
  const int n = 22;
  fs::create_directory(P("frames"));
  for (int k = 0; k < n; ++k) {
    testing::Scene scene{std::nullopt, {{RobotId{TeamColor::kBlue, 1}, robot}}, {}};
    if (k < 10 || k >= 15) scene.ball = ball_at(k);
    char name[32];
    std::snprintf(name, sizeof name, "f%03d.png", k);
    ASSERT_TRUE(cv::imwrite(P("frames/" + std::string(name)), testing::Draw(truth, scene)));
  }
  std::string out, err;
  // --start 0.07 s skips two frames; --frames caps the rest.
  ASSERT_EQ(Run("detect --calib " + P("calib.yaml") + " --video '" + P("frames/f*.png") +
                    "' --period 0.035 --start 0.07 --frames 19 --csv " + P("t.csv"),
                &out, &err),
            0)
      << err;
  EXPECT_NE(err.find("19 frames from 2"), std::string::npos) << err;
  EXPECT_NE(err.find("frames/s"), std::string::npos) << err;
  const auto rows = sb::testing::ReadCsv(P("t.csv"));
  ASSERT_EQ(rows.size(), 19u);
  for (const auto& row : rows) {
    const int k = std::stoi(row.at("frame"));
    EXPECT_NEAR(sb::testing::Num(row, "time_s"), k * period, 1e-9);
    const bool visible = k < 10 || k >= 15;
    ASSERT_EQ(row.at("ball_found"), visible ? "1" : "0") << "frame " << k;
    if (visible) {
      EXPECT_NEAR(sb::testing::Num(row, "ball_x"), ball_at(k).x, 0.002) << k;
      EXPECT_NEAR(sb::testing::Num(row, "ball_y"), ball_at(k).y, 0.002) << k;
    }
    if (k == 15) {
      EXPECT_EQ(row.at("ball_full_frame"), "0") << "not found in the predicted window";
    }
    if (k >= 5) {
      // Once it has a velocity. It rolls with 0.3 m/s^2 deceleration; the drawn ball
      // does not (7 mm over the gap).
      EXPECT_NEAR(sb::testing::Num(row, "pred_x"), ball_at(k).x, 0.02) << k;
      EXPECT_NEAR(sb::testing::Num(row, "pred_y"), ball_at(k).y, 0.005) << k;
    } else if (k == 2) {
      EXPECT_EQ(row.at("pred_x"), "");  // nothing measured yet
    }
    EXPECT_EQ(row.at("blue1_found"), "1");
    EXPECT_NEAR(sb::testing::Num(row, "blue1_x"), robot.x, 0.002);
    EXPECT_NEAR(sb::testing::Num(row, "blue1_theta"), robot.theta, 0.03);
    EXPECT_EQ(row.at("yellow0_found"), "0");
    EXPECT_EQ(row.at("yellow0_x"), "");
  }
  // The g-h filter through the same choice table.
  ASSERT_EQ(Run("detect --calib " + P("calib.yaml") + " --video '" + P("frames/f*.png") +
                    "' --predictor gh --csv " + P("g.csv"),
                &out, &err),
            0)
      << err;
  EXPECT_EQ(sb::testing::ReadCsv(P("g.csv")).size(), static_cast<std::size_t>(n));
  EXPECT_EQ(Run("detect --calib " + P("calib.yaml") + " --video '" + P("frames/f*.png") +
                    "' --predictor alphabeta",
                &out, &err),
            2);
  EXPECT_NE(err.find("--predictor"), std::string::npos) << err;
}

TEST_F(CliTest, VideoFileOfTheWrongSizeIsRefusedWithNoOutput) {
  io::SaveCalibration(P("calib.yaml"), testing::TrueCamera());
  {
    cv::VideoWriter w(P("small.avi"), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0,
                      cv::Size(320, 240), true);
    ASSERT_TRUE(w.isOpened());
    for (int k = 0; k < 3; ++k) w.write(cv::Mat(240, 320, CV_8UC3, cv::Scalar(0, 0, 0)));
  }
  std::string out, err;
  EXPECT_EQ(Run("detect --calib " + P("calib.yaml") + " --video " + P("small.avi") + " --csv " +
                    P("o.csv") + " --overlay " + P("o.avi"),
                &out, &err),
            2);
  EXPECT_NE(err.find("small.avi: frame 0 is 320x240"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(P("o.csv")));
  EXPECT_FALSE(fs::exists(P("o.avi")));
  EXPECT_EQ(FileCount(), 2);  // calib.yaml and small.avi: no temporary left
}

}  // namespace
}  // namespace sb::vision
