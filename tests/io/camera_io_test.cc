// The camera YAML reader: values land in the struct, unknown keys and bad
// values are ConfigErrors naming file, line and key.

#include "io/camera_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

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
    LoadCameraConfig(path);
  } catch (const ConfigError& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "";
}

TEST(CameraIo, ReadsEveryGroup) {
  const std::string path = WriteTemp(
      "model:\n"
      "  position: [0.1, -0.2, 2.2]\n"
      "  tilt_deg: 5\n"
      "  fov_y_deg: 42\n"
      "  k1: -0.1\n"
      "  k2: 0.01\n"
      "imperfections:\n"
      "  noise_sigma: 3.5\n"
      "  exposure_s: 0.004\n"
      "  drop_rate: 0.1\n"
      "palette:\n"
      "  ball: [250, 110, 5]\n"
      "  magenta: [200, 0, 200]\n"
      "  teal: [0, 128, 128]\n");
  const camera::CameraConfig c = LoadCameraConfig(path);
  std::filesystem::remove(path);
  EXPECT_EQ(c.model.position, (Vec3{0.1, -0.2, 2.2}));
  EXPECT_EQ(c.model.tilt_deg, 5);
  EXPECT_EQ(c.model.fov_y_deg, 42);
  EXPECT_EQ(c.model.k1, -0.1);
  EXPECT_EQ(c.model.k2, 0.01);
  EXPECT_EQ(c.model.width_px, 640);  // untouched default
  EXPECT_EQ(c.imperfections.noise_sigma, 3.5);
  EXPECT_EQ(c.imperfections.exposure_s, 0.004);
  EXPECT_EQ(c.imperfections.drop_rate, 0.1);
  EXPECT_EQ(c.imperfections.vignetting, camera::Imperfections{}.vignetting);
  EXPECT_EQ(*c.palette.Find("ball"), cv::Vec3b(5, 110, 250));  // RGB in the file, BGR in memory
  EXPECT_EQ(*c.palette.Find("magenta"), cv::Vec3b(200, 0, 200));
  ASSERT_NE(c.palette.Find("teal"), nullptr);  // a new class colour, appended
  EXPECT_EQ(*c.palette.Find("teal"), cv::Vec3b(128, 128, 0));
  EXPECT_EQ(c.palette.classes.size(), camera::DefaultClassColors().size() + 1);
}

TEST(CameraIo, UnknownKeyNamesFileLineAndKey) {
  const std::string e = ErrorOf("model:\n  tilt_deg: 3\n  zoom: 2\n");
  EXPECT_NE(e.find(":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("model.zoom"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  const std::string top = ErrorOf("imperfections: {noise_sigma: 1}\ncolour: red\n");
  EXPECT_NE(top.find(":2:"), std::string::npos) << top;
  EXPECT_NE(top.find("colour"), std::string::npos) << top;
}

TEST(CameraIo, BadValuesNameTheKeyAndLine) {
  const std::string fov = ErrorOf("model:\n  k1: 0\n  fov_y_deg: 5\n");
  EXPECT_NE(fov.find(":3:"), std::string::npos) << fov;
  EXPECT_NE(fov.find("model.fov_y_deg"), std::string::npos) << fov;
  EXPECT_NE(ErrorOf("imperfections:\n  noise_sigma: -2\n").find("imperfections.noise_sigma"),
            std::string::npos);
  EXPECT_NE(ErrorOf("model:\n  tilt_deg: steep\n").find("wrong type"), std::string::npos);
  EXPECT_NE(ErrorOf("model:\n  position: [0, 0]\n").find("model.position"), std::string::npos);
  EXPECT_NE(ErrorOf("palette:\n  ball: [300, 0, 0]\n").find("palette.ball"), std::string::npos);
  EXPECT_NE(ErrorOf("model: [1, 2]\n").find("expected a mapping"), std::string::npos);
}

TEST(CameraIo, MissingFileIsAConfigError) {
  EXPECT_THROW(LoadCameraConfig("/nonexistent/camera.yaml"), ConfigError);
}

}  // namespace
}  // namespace sb::io
