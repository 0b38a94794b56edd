// `soccerbench detect`: runs the vision pipeline over image files in order
// (so the dynamic windows carry from frame to frame) and prints detections;
// with --video, tracks a video or image sequence (tools/detect_video.cc).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "codec/codec.h"
#include "common/angle.h"
#include "io/files.h"
#include "io/vision_io.h"
#include "io/yaml_util.h"
#include "tools/commands.h"
#include "tools/detect_video.h"
#include "tools/pattern_args.h"
#include "vision/pipeline.h"

namespace sb::tools {
namespace {

nlohmann::json ToJson(const std::string& image, const vision::Detections& d) {
  nlohmann::json j;
  j["image"] = image;
  if (d.ball.found) {
    j["ball"] = {{"x", d.ball.world.x}, {"y", d.ball.world.y}};
  } else {
    j["ball"] = nullptr;
  }
  j["robots"] = nlohmann::json::array();
  for (const vision::RobotDetection& r : d.robots) {
    if (!r.found) continue;
    j["robots"].push_back({{"team", TeamName(r.id.team)},
                           {"id", r.id.id},
                           {"x", r.pose.x},
                           {"y", r.pose.y},
                           {"theta", r.pose.theta}});
  }
  return j;
}

void PrintText(const std::string& image, const vision::Detections& d) {
  std::printf("%s:", image.c_str());
  if (d.ball.found) {
    std::printf(" ball (%.4f, %.4f) m%s", d.ball.world.x, d.ball.world.y,
                d.ball.fallback ? " [full frame]" : "");
  } else {
    std::printf(" ball not found");
  }
  for (const vision::RobotDetection& r : d.robots) {
    if (!r.found) continue;
    std::printf(" | %c%d (%.4f, %.4f) m %.1f deg", r.id.team == TeamColor::kYellow ? 'Y' : 'B',
                r.id.id, r.pose.x, r.pose.y, RadToDeg(r.pose.theta));
  }
  std::printf(" | %.3f ms\n", d.elapsed_ms);
}

// Robot height, shapes and the ball's size come from the patterns.
void ApplyPatterns(const PatternArgs& args, vision::VisionConfig* config) {
  config->patterns = ApplyPatternOptions(args, config->patterns);
  config->ball.radius_m = 0.5 * config->patterns[0].ball_diameter_m;
  if (config->patterns[1].ball_diameter_m != config->patterns[0].ball_diameter_m) {
    throw std::invalid_argument("--yellow-pattern and --blue-pattern give different balls");
  }
}

}  // namespace

void AddDetectCommand(CLI::App& app, Handler* run) {
  struct Options {
    std::string calib, colors, overlay;
    bool json = false;
    double period_s = 0.035;
    double vmax_mps = 4.0;
    std::vector<std::string> images;
    PatternArgs patterns;
    DetectVideoOptions video;
    int frames = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "detect", "Detect the ball and robots in image files (a sequence, in the order given)");
  cmd->add_option("--calib", o->calib, "calibration YAML from `soccerbench calibrate`")->required();
  cmd->add_option("--colors", o->colors,
                  "colour classes YAML (default: built-in, config/colors.yaml)");
  cmd->add_flag("--json", o->json, "print one JSON array, one object per image");
  cmd->add_option("--overlay", o->overlay,
                  "directory to write each frame with windows, detections and ids drawn on it "
                  "(with --video: one .avi)");
  auto* period = cmd->add_option("--period", o->period_s,
                                 "seconds between images (T of eq. (3); --video: default 1/fps)")
                     ->check(Within(1e-4, 10.0));
  auto* video = cmd->add_option("--video", o->video.video,
                                "track a video file, or a glob of PNG/JPEG files in name order "
                                "('frames/*.png'); one CSV row per frame");
  cmd->add_option("--start", o->video.start_s,
                  "--video: first frame at this time in seconds (rounded to a frame; default 0)")
      ->check(Within(0.0, 1e7))
      ->needs(video);
  auto* frames = cmd->add_option("--frames", o->frames, "--video: at most this many frames")
                     ->check(Within(1, 1000000000))
                     ->needs(video);
  cmd->add_option("--csv", o->video.csv, "--video: per-frame CSV to write")->needs(video);
  AddChoiceOption(cmd, "--predictor", &o->video.predictor,
                  "--video: ball filter that places the search window")
      ->needs(video);
  cmd->add_option("--vmax", o->vmax_mps, "fastest ball speed in m/s (v_max of eq. (3))")
      ->check(Within(0.01, 100.0));
  auto* images = cmd->add_option("images", o->images, "PNG/JPEG images")->excludes(video);
  auto* json = cmd->get_option("--json");
  AddPatternOptions(cmd, &o->patterns);
  cmd->callback([o, run, period, frames, video, images, json] {
    if (video->count() == 0 && images->count() == 0) {
      throw CLI::RequiredError("images (or --video)");
    }
    if (video->count() > 0) {
      if (json->count() > 0) throw CLI::ValidationError("--json", "not with --video (use --csv)");
      *run = [o, period, frames] {
        DetectVideoOptions v = o->video;
        if (!o->colors.empty()) v.other_inputs = {o->colors};
        v.overlay = o->overlay;
        v.progress = ::isatty(2) != 0;
        if (period->count() > 0) v.period_s = o->period_s;
        if (frames->count() > 0) v.frames = o->frames;
        const vision::Calibration calib = io::LoadCalibration(o->calib);
        vision::VisionConfig config;
        if (!o->colors.empty()) config.colors = io::LoadColorClasses(o->colors);
        config.ball_vmax_mps = o->vmax_mps;
        ApplyPatterns(o->patterns, &config);
        for (const std::string& f : PatternInputs(o->patterns)) v.other_inputs.push_back(f);
        const DetectVideoSummary s = DetectVideo(v, config, calib);
        const double fps = s.tracking_s > 0 ? s.frames / s.tracking_s : 0.0;
        std::fprintf(stderr,
                     "detect --video: %d frames from %d, ball found %.2f %%, robots found "
                     "%.2f %% of 6, tracking %.0f frames/s (%.3f ms/frame, decoding excluded)\n",
                     s.frames, s.first_frame, 100.0 * s.ball_found / s.frames,
                     100.0 * s.robots_found / (6.0 * s.frames), fps, 1e3 * s.tracking_s / s.frames);
        return 0;
      };
      return;
    }
    *run = [o] {
      const vision::Calibration calib = io::LoadCalibration(o->calib);
      vision::VisionConfig config;
      if (!o->colors.empty()) config.colors = io::LoadColorClasses(o->colors);
      config.period_s = o->period_s;
      config.ball_vmax_mps = o->vmax_mps;
      ApplyPatterns(o->patterns, &config);
      std::optional<vision::VisionPipeline> built;
      try {
        built.emplace(config, calib);
      } catch (const std::invalid_argument& e) {
        throw io::ConfigError(std::string(e.what()).rfind("vision.", 0) == 0
                                  ? std::string("detect: ") + e.what()
                                  : o->calib + ": " + e.what());
      }
      vision::VisionPipeline& pipeline = *built;
      // Overlays: checked before any frame is processed. One per image, never onto an
      // input image, never two images onto one overlay.
      std::vector<std::string> overlay_of(o->images.size());
      if (!o->overlay.empty()) {
        std::error_code ec;
        const bool exists = std::filesystem::is_directory(o->overlay, ec);
        if (!exists) io::CheckOutputPath("--overlay", o->overlay);  // its parent must be writable
        std::vector<std::pair<std::string, std::string>> outputs;
        for (std::size_t k = 0; k < o->images.size(); ++k) {
          overlay_of[k] = (std::filesystem::path(o->overlay) /
                           (std::filesystem::path(o->images[k]).stem().string() + ".png"))
                              .string();
          outputs.emplace_back("overlay of " + o->images[k], overlay_of[k]);
        }
        io::CheckDistinctOutputs(outputs);
        if (!exists) {
          std::filesystem::create_directory(o->overlay, ec);
          if (ec) throw io::ConfigError("--overlay " + o->overlay + ": " + ec.message());
        }
        for (const std::string& dst : overlay_of) {
          io::CheckOutputPath("--overlay", dst, o->images, /*image=*/true);
        }
      }
      int status = 0;
      nlohmann::json all = nlohmann::json::array();
      for (std::size_t k = 0; k < o->images.size(); ++k) {
        const std::string& path = o->images[k];
        std::string error;
        cv::Mat img;
        try {
          img = io::ReadCameraImage(path, calib.image_size());
        } catch (const io::ConfigError& e) {
          error = e.what();
        }
        if (!error.empty()) {
          std::cerr << "soccerbench: " << error << "\n";
          status = 2;
          pipeline.Reset();  // the sequence is broken: search the next frame whole
          if (o->json) {
            all.push_back({{"image", path},
                           {"ball", nullptr},
                           {"robots", nlohmann::json::array()},
                           {"error", error}});
          }
          continue;
        }
        const vision::Detections d = pipeline.Process(img, static_cast<double>(k) * o->period_s);
        if (o->json) {
          all.push_back(ToJson(path, d));
        } else {
          PrintText(path, d);
        }
        if (!o->overlay.empty()) {
          cv::Mat out = img.clone();
          pipeline.DrawOverlay(out, d);
          const std::string& dst = overlay_of[k];
          const std::string tmp = io::TempPathFor(dst);
          if (!codec::WriteImage(tmp, out)) {
            std::filesystem::remove(tmp);
            std::cerr << "soccerbench: " << dst << ": cannot write overlay\n";
            status = 2;
          } else {
            io::CommitTemp(tmp, dst);
          }
        }
      }
      if (o->json) std::cout << all.dump(2) << "\n";
      return status;
    };
  });
}

}  // namespace sb::tools
