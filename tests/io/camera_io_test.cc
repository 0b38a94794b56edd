// The one camera reader: the keys of a `--camera` file, a config's and a scenario's
// `camera:` block give the same camera; the old model: / imperfections: blocks and bad
// values are ConfigErrors naming file, line and key.

#include "io/camera_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/record.h"
#include "io/scenario_io.h"
#include "match/match.h"

namespace sb::io {
namespace {

std::string WriteTemp(const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / ("camera_io_test_" + std::to_string(::getpid()) + "_" +
                                   std::to_string(std::hash<std::string>{}(text)) + ".yaml"))
                               .string();
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& text) {
  const std::string path = WriteTemp(text);
  try {
    LoadCameraFile(path);
  } catch (const ConfigError& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "";
}

// Every key of the description, each away from its default.
const char* const kEveryKey =
    "width_px: 800\n"
    "height_px: 600\n"
    "position: [0.1, -0.2, 2.2]\n"
    "tilt_deg: 5\n"
    "roll_deg: 1.5\n"
    "yaw_deg: -2\n"
    "fov_y_deg: 42\n"
    "k1: -0.1\n"
    "k2: 0.01\n"
    "noise_sigma: 3.5\n"
    "vignetting: 0.3\n"
    "lighting_gradient: 0.1\n"
    "light_gain: 0.8\n"
    "flicker: 0.05\n"
    "exposure_s: 0.004\n"
    "drop_rate: 0.1\n"
    "max_blur_samples: 8\n"
    "palette:\n"
    "  field: [10, 20, 30]\n"
    "  ball: [250, 110, 5]\n"
    "  teal: [0, 128, 128]\n";

// The camera a match builds from the overrides.
camera::CameraConfig Built(const match::CameraOverrides& o) {
  match::MatchOptions m;
  m.camera = o;
  return match::BuildMatchConfig(m).camera;
}

void ExpectSameCamera(const camera::CameraConfig& a, const camera::CameraConfig& b) {
  const camera::CameraModel &ma = a.model, &mb = b.model;
  EXPECT_EQ(ma.width_px, mb.width_px);
  EXPECT_EQ(ma.height_px, mb.height_px);
  EXPECT_EQ(ma.position, mb.position);
  EXPECT_EQ(ma.tilt_deg, mb.tilt_deg);
  EXPECT_EQ(ma.roll_deg, mb.roll_deg);
  EXPECT_EQ(ma.yaw_deg, mb.yaw_deg);
  EXPECT_EQ(ma.fov_y_deg, mb.fov_y_deg);
  EXPECT_EQ(ma.k1, mb.k1);
  EXPECT_EQ(ma.k2, mb.k2);
  const camera::Imperfections &ia = a.imperfections, &ib = b.imperfections;
  EXPECT_EQ(ia.noise_sigma, ib.noise_sigma);
  EXPECT_EQ(ia.vignetting, ib.vignetting);
  EXPECT_EQ(ia.lighting_gradient, ib.lighting_gradient);
  EXPECT_EQ(ia.light_gain, ib.light_gain);
  EXPECT_EQ(ia.flicker, ib.flicker);
  EXPECT_EQ(ia.exposure_s, ib.exposure_s);
  EXPECT_EQ(ia.drop_rate, ib.drop_rate);
  EXPECT_EQ(ia.max_blur_samples, ib.max_blur_samples);
  EXPECT_EQ(a.palette.field, b.palette.field);
  EXPECT_EQ(a.palette.classes, b.palette.classes);
}

// "a: 1\nb: 2\n" -> "camera:\n  a: 1\n  b: 2\n".
std::string AsBlock(const std::string& keys) {
  std::istringstream in(keys);
  std::string out = "camera:\n", line;
  while (std::getline(in, line)) out += "  " + line + "\n";
  return out;
}

TEST(CameraIo, EveryKeyLandsInTheCamera) {
  const std::string path = WriteTemp(kEveryKey);
  const camera::CameraConfig c = Built(LoadCameraFile(path));
  std::filesystem::remove(path);
  // The truth, set by hand on the defaults.
  camera::CameraConfig want;
  want.model.width_px = 800;
  want.model.height_px = 600;
  want.model.position = {0.1, -0.2, 2.2};
  want.model.tilt_deg = 5;
  want.model.roll_deg = 1.5;
  want.model.yaw_deg = -2;
  want.model.fov_y_deg = 42;
  want.model.k1 = -0.1;
  want.model.k2 = 0.01;
  want.imperfections = {3.5, 0.3, 0.1, 0.8, 0.05, 0.004, 0.1, 8};
  want.palette.field = cv::Vec3b(30, 20, 10);  // RGB in the file, BGR in memory
  for (camera::ClassColor& cc : want.palette.classes) {
    if (cc.name == "ball") cc.bgr = cv::Vec3b(5, 110, 250);
  }
  want.palette.classes.push_back({"teal", cv::Vec3b(128, 128, 0)});  // a new class, appended
  ExpectSameCamera(c, want);
}

// The same keys through each entry point: a --camera file, a match config's camera:
// block, a scenario's camera: block. Same camera, same run identity.
TEST(CameraIo, TheSameDescriptionThroughEveryEntryPointGivesTheSameCamera) {
  const std::string file = WriteTemp(kEveryKey);
  const std::string config = WriteTemp("duration_s: 20\n" + AsBlock(kEveryKey));
  const match::CameraOverrides by_file = LoadCameraFile(file);
  const match::MatchOptions by_config = LoadMatchConfigFile(config).options;
  const match::Scenario by_scenario = ParseScenario(AsBlock(kEveryKey), "s.yaml");
  std::filesystem::remove(file);
  std::filesystem::remove(config);
  ExpectSameCamera(Built(by_config.camera), Built(by_file));
  ExpectSameCamera(Built(by_scenario.options.camera), Built(by_file));
  match::MatchOptions with_file;
  with_file.camera = by_file;
  const auto run = RunJson(with_file, 1, 1, std::nullopt).at("camera");
  EXPECT_EQ(RunJson(by_config, 1, 1, std::nullopt).at("camera"), run);
  EXPECT_EQ(RunJson(by_scenario.options, 1, 1, std::nullopt).at("camera"), run);
  // Every key is in the run identity.
  EXPECT_EQ(run.at("fov_y_deg"), 42.0);
  EXPECT_EQ(run.at("max_blur_samples"), 8);
  EXPECT_EQ(run.at("position"), nlohmann::json::array({0.1, -0.2, 2.2}));
  EXPECT_EQ(run.at("palette").at(2), nlohmann::json({{"name", "teal"}, {"rgb", {0, 128, 128}}}));
}

// The first seven keys alone keep the run object of before: the extra ones are absent.
TEST(CameraIo, TheFirstSevenKeysKeepTheRunObjectAsBefore) {
  // Byte for byte, in order.
  EXPECT_EQ(RunJson(match::MatchOptions{}, 1, 1, std::nullopt).at("camera").dump(),
            R"({"noise_sigma":null,"vignetting":null,"flicker":null,"exposure_s":null,)"
            R"("drop_rate":null,"tilt_deg":null,"k1":null})");
}

TEST(CameraIo, OverridesMergeKeyByKey) {
  match::CameraOverrides base, over;
  base.noise_sigma = 3;
  base.tilt_deg = 2;
  base.palette = {{"ball", cv::Vec3b(1, 2, 3)}, {"teal", cv::Vec3b(4, 5, 6)}};
  over.noise_sigma = 5;
  over.palette = {{"teal", cv::Vec3b(7, 8, 9)}};
  base.MergeFrom(over);
  EXPECT_EQ(base.noise_sigma, 5.0);
  EXPECT_EQ(base.tilt_deg, 2.0);
  ASSERT_EQ(base.palette.size(), 2u);
  EXPECT_EQ(base.palette[1].bgr, cv::Vec3b(7, 8, 9));
}

TEST(CameraIo, TheOldBlocksAreRefusedWithTheNewForm) {
  const std::string model = ErrorOf("model:\n  fov_y_deg: 40\n  k1: -0.05\n");
  // The line of the keys to move.
  EXPECT_NE(model.find(":2: model: is no longer a block: write its keys (width_px,"),
            std::string::npos)
      << model;
  EXPECT_NE(model.find("'fov_y_deg: 40', not 'model: {fov_y_deg: 40}'"), std::string::npos)
      << model;
  const std::string im = ErrorOf("tilt_deg: 3\nimperfections: {noise_sigma: 1}\n");
  EXPECT_NE(im.find(":2: imperfections: is no longer a block"), std::string::npos) << im;
  EXPECT_NE(im.find("max_blur_samples"), std::string::npos) << im;
  // In a config it is the camera: block's key.
  try {
    ParseScenario("camera:\n  model: {tilt_deg: 4}\n", "s.yaml");
    ADD_FAILURE() << "the old form was read";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:2: camera.model: is no longer a block"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NE(ErrorOf("camera: {tilt_deg: 4}\n").find(":1: camera: a camera file holds the keys"),
            std::string::npos);
}

TEST(CameraIo, UnknownKeyNamesFileLineAndKey) {
  const std::string e = ErrorOf("tilt_deg: 3\nzoom: 2\n");
  EXPECT_NE(e.find(":2: zoom: unknown key"), std::string::npos) << e;
  const std::string pal = ErrorOf("palette:\n  Ball: [1, 2, 3]\n");
  EXPECT_NE(pal.find(":2: palette.Ball:"), std::string::npos) << pal;
}

TEST(CameraIo, BadValuesNameTheKeyAndLine) {
  const std::string fov = ErrorOf("k1: 0\nfov_y_deg: 5\n");
  EXPECT_NE(fov.find(":2: fov_y_deg: must be in (10, 170) degrees"), std::string::npos) << fov;
  EXPECT_NE(ErrorOf("noise_sigma: -2\n").find(":1: noise_sigma: must be in [0, 255]"),
            std::string::npos);
  EXPECT_NE(ErrorOf("tilt_deg: steep\n").find("wrong type"), std::string::npos);
  EXPECT_NE(ErrorOf("position: [0, 0]\n").find("position: must be [x, y, z]"), std::string::npos);
  EXPECT_NE(ErrorOf("position: [0, 0, 0.05]\n").find(":1: position: must be at least 0.1 m"),
            std::string::npos);
  EXPECT_NE(ErrorOf("palette:\n  ball: [300, 0, 0]\n").find(":2: palette.ball"), std::string::npos);
  EXPECT_NE(ErrorOf("max_blur_samples: 0\n").find(":1: max_blur_samples: must be in [1, 64]"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[1, 2]\n").find("expected a mapping"), std::string::npos);
}

TEST(CameraIo, MissingFileIsAConfigError) {
  EXPECT_THROW(LoadCameraFile("/nonexistent/camera.yaml"), ConfigError);
}

}  // namespace
}  // namespace sb::io
