// `soccerbench colors`: learns colour-class thresholds from labelled pixels of a
// real (or rendered) frame, reports how well the classes separate, and writes a
// colours file for `detect --colors` / `match`.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "io/files.h"
#include "io/vision_io.h"
#include "tools/commands.h"
#include "vision/color_learning.h"

namespace sb::tools {

void AddColorsCommand(CLI::App& app, Handler* run) {
  struct Options {
    std::string image, samples, out, base;
    bool json = false;
    double min_self = 0.95;
    std::string model = "box";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "colors", "Learn colour-class thresholds from labelled pixels of a frame (points or boxes)");
  cmd->add_option("--image", o->image, "PNG/JPEG frame the samples are taken from")->required();
  cmd->add_option("--samples", o->samples,
                  "YAML: class: [[u, v], {rect: [x, y, w, h]}, ...] in pixels")
      ->required();
  cmd->add_option("--out", o->out, "colours YAML to write (every class: learned and kept)")
      ->required();
  cmd->add_option("--base", o->base,
                  "colours YAML whose classes are kept where not learned (default: built-in)");
  cmd->add_option("--min-self", o->min_self,
                  "warn when a class keeps less than this share of its own samples (default 0.95)")
      ->check(Within(0.0, 1.0));
  cmd->add_option("--model", o->model,
                  "box: one HSV box per class (readable, editable); samples: the sample colours "
                  "themselves, within a colour angle (follows curved clusters)")
      ->check(CLI::IsMember({"box", "samples"}));
  cmd->add_flag("--json", o->json, "print the report as JSON");
  cmd->callback([o, run] {
    *run = [o] {
      io::CheckOutputPath("--out", o->out, {o->image, o->samples, o->base});
      const cv::Mat img = io::ReadCameraImage(o->image, cv::Size());
      const std::vector<vision::ClassSamples> samples = io::LoadColorSamples(o->samples);
      const vision::ColorClasses base =
          o->base.empty() ? vision::ColorClasses{} : io::LoadColorClasses(o->base);
      vision::ColorLearning learned;
      try {
        learned = vision::LearnColorClasses(
            img, samples, base,
            o->model == "box" ? vision::LearnedModel::kBox : vision::LearnedModel::kSamples);
      } catch (const std::invalid_argument& e) {
        throw io::ConfigError(o->samples + ": " + e.what());
      }
      int warnings = 0;
      nlohmann::json report = {{"classes", nlohmann::json::array()},
                               {"overlaps", nlohmann::json::array()}};
      for (const vision::LearnedClass& l : learned.learned) {
        const double self = l.pixels ? 1.0 * l.as_self / l.pixels : 0.0;
        report["classes"].push_back({{"name", l.name},
                                     {"h", {l.range.h_min, l.range.h_max}},
                                     {"s", {l.range.s_min, l.range.s_max}},
                                     {"v", {l.range.v_min, l.range.v_max}},
                                     {"pixels", l.pixels},
                                     {"as_self", self},
                                     {"confused_with", l.confused},
                                     {"as_confused", l.as_confused},
                                     {"span_px", {l.span_x_px, l.span_y_px}}});
        if (!o->json) {
          std::printf("%-12s h [%3d, %3d] s [%3d, %3d] v [%3d, %3d]  %5d px  %5.1f %% as itself",
                      l.name.c_str(), l.range.h_min, l.range.h_max, l.range.s_min, l.range.s_max,
                      l.range.v_min, l.range.v_max, l.pixels, 100.0 * self);
          if (l.as_confused > 0) {
            std::printf(", %d as %s", l.as_confused, l.confused.c_str());
          }
          std::printf("\n");
        }
        for (const std::string& w : vision::SamplingWarnings(l)) {
          std::cerr << "soccerbench colors: warning: " << w << "\n";
          ++warnings;
        }
        if (self < o->min_self) {
          std::cerr << "soccerbench colors: warning: only " << l.as_self << " of " << l.pixels
                    << " '" << l.name << "' samples classify as '" << l.name << "'"
                    << (l.confused.empty() ? "" : " (most others: '" + l.confused + "')") << "\n";
          ++warnings;
        }
      }
      for (const vision::ClassOverlap& ov : learned.overlaps) {
        report["overlaps"].push_back({{"a", ov.a},
                                      {"b", ov.b},
                                      {"shared", ov.shared},
                                      {"a_in_b", ov.a_in_b},
                                      {"b_in_a", ov.b_in_a}});
        std::cerr << "soccerbench colors: warning: classes '" << ov.a << "' and '" << ov.b
                  << "' overlap (" << static_cast<int>(100.0 * ov.shared + 0.5)
                  << " % of the smaller box; " << ov.a_in_b << " '" << ov.a << "' samples in '"
                  << ov.b << "', " << ov.b_in_a << " '" << ov.b << "' samples in '" << ov.a
                  << "'; the earlier class in the file wins)\n";
        ++warnings;
      }
      report["warnings"] = warnings;
      io::WriteFileAtomic(o->out, io::ColorClassesToYaml(learned.classes));
      if (o->json) {
        std::cout << report.dump(2) << "\n";
      } else {
        std::printf("wrote %s (%zu classes learned, %d warnings)\n", o->out.c_str(),
                    learned.learned.size(), warnings);
      }
      return 0;
    };
  });
}

}  // namespace sb::tools
