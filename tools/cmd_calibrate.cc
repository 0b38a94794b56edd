// `soccerbench calibrate`: fits an image -> world calibration (bilinear map of
// the paper's eq. (2), homography, or camera model) to point pairs and writes it.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/landmarks.h"
#include "io/files.h"
#include "io/vision_io.h"
#include "tools/commands.h"
#include "vision/calibration.h"

namespace sb::tools {
namespace {

cv::Size ParseImageSize(const std::string& s) {
  const auto x = s.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    std::size_t end_w = 0, end_h = 0;
    const int w = std::stoi(s.substr(0, x), &end_w);
    const int h = std::stoi(s.substr(x + 1), &end_h);
    if (end_w != x || end_h != s.size() - x - 1 || w <= 0 || h <= 0) {
      throw std::invalid_argument("bad");
    }
    return {w, h};
  } catch (const std::exception&) {
    throw std::invalid_argument("--image-size '" + s + "': expected WIDTHxHEIGHT, e.g. 640x480");
  }
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, Handler* run) {
  struct Options {
    std::string points, image_size, out;
    vision::CalibModel model = vision::CalibModel::kCamera;
    bool list_landmarks = false;  // read through count(): the callback runs before it is set
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Fit an image->world calibration to point pairs and print its residual");
  auto* list = cmd->add_flag("--list-landmarks", o->list_landmarks,
                             "print the landmark names a points file may use, with x y z (m)");
  cmd->add_option("--points", o->points,
                  "YAML file: points: [{u: px, v: px, x: m, y: m, z: m (optional)} or "
                  "{u: px, v: px, name: landmark}, ...]")
      ->excludes(list);
  AddChoiceOption(cmd, "--model", &o->model, "bilinear (the paper's eq. (2)), homography or camera")
      ->excludes(list);
  cmd->add_option("--image-size", o->image_size,
                  "WIDTHxHEIGHT (default: the points file's image_size, else 640x480)");
  cmd->add_option("--out", o->out, "calibration YAML to write")->excludes(list);
  cmd->callback([o, run, cmd] {
    if (cmd->count("--list-landmarks") > 0) {
      *run = [] {
        for (const NamedLandmark& l : FieldLandmarks(FieldGeometry{})) {
          std::printf("%-40s %8.4f %8.4f %8.4f\n", l.name.c_str(), l.point.x, l.point.y, l.point.z);
        }
        return 0;
      };
      return;
    }
    for (const char* required : {"--points", "--out"}) {
      if (cmd->count(required) == 0) {
        throw CLI::RequiredError(required);
      }
    }
    *run = [o] {
      io::CheckOutputPath("--out", o->out, {o->points});
      const io::PointFile pf = io::LoadPointFile(o->points);
      cv::Size size(640, 480);
      if (pf.image_size) size = *pf.image_size;
      if (!o->image_size.empty()) size = ParseImageSize(o->image_size);
      const vision::CalibModel model = o->model;
      vision::Calibration c;
      try {
        c = vision::Calibration::Fit(pf.points, model, size);
      } catch (const cv::Exception& e) {
        // OpenCV refusing the points is bad input (exit 2), not an internal error.
        throw io::ConfigError(o->points + ": calibration failed: " + e.err);
      } catch (const std::invalid_argument& e) {
        throw io::ConfigError(o->points + ": " + e.what());
      }
      io::SaveCalibration(o->out, c);
      std::printf("model %s, %d of %zu points fitted, image %dx%d, residual RMS %.3f mm -> %s\n",
                  ChoiceName(model), c.params().num_points, pf.points.size(), size.width,
                  size.height, c.rms_mm(), o->out.c_str());
      return 0;
    };
  });
}

}  // namespace sb::tools
