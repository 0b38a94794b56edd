// CameraConfig::Validate rejects bad values with a message naming the field.

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

#include "sim/camera/renderer.h"

namespace sb::camera {
namespace {

void ExpectRejected(const std::function<void(CameraConfig&)>& change, const std::string& field) {
  CameraConfig c;
  change(c);
  try {
    c.Validate();
    ADD_FAILURE() << "accepted a bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
  EXPECT_THROW(Renderer(c, 1), std::invalid_argument) << field;
}

TEST(CameraConfig, DefaultsAreValid) { EXPECT_NO_THROW(CameraConfig{}.Validate()); }

TEST(CameraConfig, BadValuesNameTheField) {
  ExpectRejected([](CameraConfig& c) { c.model.width_px = 0; }, "model.width_px");
  ExpectRejected([](CameraConfig& c) { c.model.height_px = -3; }, "model.height_px");
  ExpectRejected([](CameraConfig& c) { c.model.fov_y_deg = 10; }, "model.fov_y_deg");
  ExpectRejected([](CameraConfig& c) { c.model.fov_y_deg = 170; }, "model.fov_y_deg");
  ExpectRejected([](CameraConfig& c) { c.model.fov_y_deg = std::nan(""); }, "model.fov_y_deg");
  ExpectRejected([](CameraConfig& c) { c.model.position.z = 0.1; }, "model.position.z");
  ExpectRejected([](CameraConfig& c) { c.model.tilt_deg = 80; }, "model.tilt_deg");
  ExpectRejected([](CameraConfig& c) { c.model.k1 = -3.0; }, "model.k1");  // folds over
  ExpectRejected([](CameraConfig& c) { c.model.k2 = std::numeric_limits<double>::infinity(); },
                 "model.k2");
  ExpectRejected([](CameraConfig& c) { c.imperfections.noise_sigma = -1; },
                 "imperfections.noise_sigma");
  ExpectRejected([](CameraConfig& c) { c.imperfections.vignetting = 1.0; },
                 "imperfections.vignetting");
  ExpectRejected([](CameraConfig& c) { c.imperfections.flicker = -0.1; }, "imperfections.flicker");
  ExpectRejected([](CameraConfig& c) { c.imperfections.exposure_s = -0.001; },
                 "imperfections.exposure_s");
  ExpectRejected([](CameraConfig& c) { c.imperfections.drop_rate = 1.5; },
                 "imperfections.drop_rate");
  ExpectRejected([](CameraConfig& c) { c.ball.radius_m = 0; }, "ball.radius_m");
  ExpectRejected([](CameraConfig& c) { c.patterns[1].ids[2][0].length_m = 0.05; },
                 "patterns.blue.ids.2[0]");
  ExpectRejected([](CameraConfig& c) { c.patterns[0].ids[1][0].color = "teal"; },
                 "patterns.yellow");
  ExpectRejected([](CameraConfig& c) { c.patterns[0].robot_size_m = 0.07; },
                 "patterns.yellow.robot.size_m");
}

}  // namespace
}  // namespace sb::camera
