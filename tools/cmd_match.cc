// `soccerbench match`: one match, JSON or human summary, optional trajectory
// log, orbit plot and video.
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "match/match.h"
#include "match/scenario.h"
#include "match/trajectory.h"
#include "match/video.h"
#include "tools/commands.h"

namespace sb::tools {
namespace {

struct MatchArgs {
  std::string home = "fuzzy", away = "proportional", mode = "vision";
  std::uint64_t seed = 1;
  double duration_s = 300.0;
  int latency_ms = 35;
  std::string predictor = "kalman", calibration = "camera";
  bool json = false;
  std::string log, plot, record, config, plot_range, record_range;
};

}  // namespace

void AddMatchCommand(CLI::App& app, Handler* run) {
  auto args = std::make_shared<MatchArgs>();
  CLI::App* c = app.add_subcommand("match", "Play one match (home = yellow) and report it");
  // A repeated option takes its last value, so the bootstrap's defaults can be overridden.
  c->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  auto* o_home =
      c->add_option("--home", args->home, "home (yellow) controller: fuzzy | proportional")
          ->check(CLI::IsMember({"fuzzy", "proportional"}));
  auto* o_away = c->add_option("--away", args->away, "away (blue) controller: fuzzy | proportional")
                     ->check(CLI::IsMember({"fuzzy", "proportional"}));
  auto* o_seed = c->add_option("--seed", args->seed, "match seed (default 1)");
  auto* o_dur = c->add_option("--duration", args->duration_s, "simulated seconds (default 300)")
                    ->check(CLI::Range(0.001, 86400.0));
  auto* o_mode = c->add_option("--mode", args->mode, "vision (camera frames) | truth")
                     ->check(CLI::IsMember({"vision", "truth"}));
  auto* o_lat = c->add_option("--latency-ms", args->latency_ms, "actuation latency (default 35)")
                    ->check(CLI::Range(0, 2000));
  auto* o_pred = c->add_option("--predictor", args->predictor, "kalman | gh")
                     ->check(CLI::IsMember({"kalman", "gh"}));
  auto* o_cal = c->add_option("--calibration", args->calibration, "bilinear | homography | camera")
                    ->check(CLI::IsMember({"bilinear", "homography", "camera"}));
  c->add_flag("--json", args->json, "print one JSON object");
  c->add_option("--log", args->log, "trajectory CSV, one row per frame");
  c->add_option("--plot", args->plot, "orbit plot PNG (the paper's Figure 5)");
  c->add_option("--plot-range", args->plot_range, "plot only t0:t1 seconds");
  c->add_option("--record", args->record, "video of the frames with overlay (.avi MJPG, .mp4)");
  c->add_option("--record-range", args->record_range, "record only t0:t1 seconds");
  c->add_option("--config", args->config, "YAML match config (scenario schema, no expect)");
  c->callback([=] {
    *run = [=]() -> int {
      match::MatchOptions opt;
      std::uint64_t seed = args->seed;
      if (!args->config.empty()) {
        std::uint64_t file_seed = seed;
        opt = match::LoadMatchOptionsFile(args->config, &file_seed);
        if (!o_seed->count()) seed = file_seed;
      }
      // Command-line options given explicitly win over the config file.
      if (args->config.empty() || o_home->count()) opt.yellow_controller = args->home;
      if (args->config.empty() || o_away->count()) opt.blue_controller = args->away;
      if (args->config.empty() || o_dur->count()) opt.duration_s = args->duration_s;
      if (args->config.empty() || o_mode->count()) opt.mode = match::ParseMode(args->mode);
      if (args->config.empty() || o_lat->count()) opt.latency_ms = args->latency_ms;
      if (args->config.empty() || o_pred->count()) opt.predictor = args->predictor;
      if (args->config.empty() || o_cal->count()) opt.calib_model = args->calibration;
      const match::MatchConfig cfg = match::BuildMatchConfig(opt);

      // "t0:t1" in seconds; the whole match when empty.
      auto parse_range = [](const std::string& text, const char* flag) {
        std::pair<double, double> r{0.0, 1e300};
        if (text.empty()) return r;
        const auto colon = text.find(':');
        try {
          if (colon == std::string::npos) throw std::invalid_argument("");
          r = {std::stod(text.substr(0, colon)), std::stod(text.substr(colon + 1))};
        } catch (const std::exception&) {
          throw std::invalid_argument(std::string(flag) + ": expected t0:t1 in seconds");
        }
        return r;
      };
      const auto [t0, t1] = parse_range(args->plot_range, "--plot-range");
      const auto [r0, r1] = parse_range(args->record_range, "--record-range");
      match::ObserverList observers;
      std::unique_ptr<match::TrajectoryRecorder> traj;
      if (!args->log.empty() || !args->plot.empty()) {
        traj = std::make_unique<match::TrajectoryRecorder>();
        observers.Add(traj.get());
      }
      std::unique_ptr<match::VideoRecorder> video;
      if (!args->record.empty()) {
        const cv::Size size = opt.mode == match::Mode::kVision
                                  ? cv::Size(cfg.camera.model.width_px, cfg.camera.model.height_px)
                                  : cv::Size();
        video = std::make_unique<match::VideoRecorder>(args->record, size, cfg.sim.field,
                                                       cfg.sim.robot, 1000.0 / opt.period_ms);
        video->SetTimeRange(r0, r1);
        observers.Add(video.get());
      }
      const match::MatchResult r =
          match::RunMatch(cfg, seed, observers.empty() ? nullptr : &observers);
      if (video) video->Close();
      if (traj && !args->log.empty()) match::WriteTrajectoryCsv(args->log, *traj);
      if (traj && !args->plot.empty()) {
        const std::string title =
            "yellow " + opt.yellow_controller + " " + std::to_string(r.home.goals) + " : " +
            std::to_string(r.away.goals) + " blue " + opt.blue_controller + "  (seed " +
            std::to_string(seed) + ", " + match::ModeName(opt.mode) + ")";
        match::WriteImage(args->plot,
                          match::DrawOrbitPlot(*traj, cfg.sim.field, cfg.sim.robot, title, t0, t1));
      }
      if (args->json) {
        std::cout << match::ToJson(r).dump(2) << "\n";
      } else {
        std::cout << match::HumanSummary(r);
      }
      return 0;
    };
  });
}

}  // namespace sb::tools
