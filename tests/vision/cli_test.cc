// End-to-end: `soccerbench calibrate` and `soccerbench detect` on files made
// from the synthetic camera (exact ground truth).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/vision_io.h"
#include "tests/cli_fixture.h"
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

}  // namespace
}  // namespace sb::vision
