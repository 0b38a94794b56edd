// `soccerbench match`: one match, JSON or human summary, optional trajectory
// log, orbit plot and video.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "bench/invariants.h"
#include "io/camera_io.h"
#include "io/files.h"
#include "io/record.h"
#include "io/scenario_io.h"
#include "match/match.h"
#include "match/runner.h"
#include "report/trajectory.h"
#include "report/video.h"
#include "tools/commands.h"
#include "tools/controller_args.h"
#include "tools/pattern_args.h"

namespace sb::tools {
namespace {

struct MatchArgs {
  match::MatchOptions opt;  // defaults, overwritten by the options given
  std::uint64_t seed = 1;
  bool json = false, rule_stats = false, check_invariants = false, strict = false;
  std::string log, plot, record, record_raw, config, plot_range, record_range, camera;
  report::RawCodec raw_codec = report::RawCodec::kFfv1;  // lossless, the smallest
};

// "t0:t1" in seconds within the match [0, duration]; the whole match when empty.
// Refused before the match is played: a window outside the match, reversed or with
// a bound that is no finite number would give an empty picture or a 0-frame video.
std::pair<double, double> ParseRange(const std::string& text, const char* flag, double duration_s) {
  if (text.empty()) return {0.0, 1e300};
  const std::string what = std::string(flag) + " " + text + ": ";
  const auto colon = text.find(':');
  std::pair<double, double> r;
  try {
    if (colon == std::string::npos) throw std::invalid_argument("");
    std::size_t used0 = 0, used1 = 0;
    const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
    r = {std::stod(a, &used0), std::stod(b, &used1)};
    if (used0 != a.size() || used1 != b.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw io::ConfigError(what + "expected t0:t1 in seconds");
  }
  if (!std::isfinite(r.first) || !std::isfinite(r.second)) {
    throw io::ConfigError(what + "the bounds must be finite numbers of seconds");
  }
  if (r.first >= r.second) throw io::ConfigError(what + "t0 must be before t1");
  char match[64];
  std::snprintf(match, sizeof match, "%g", duration_s);
  if (r.first < 0.0 || r.second > duration_s) {
    throw io::ConfigError(what + "outside the match (0:" + match + " s)");
  }
  return r;
}

// Goals of a finished match, in order.
std::vector<double> GoalTimes(const match::MatchResult& r) {
  std::vector<double> t;
  for (const match::GoalEvent& g : r.goals) t.push_back(g.time_s);
  return t;
}

std::string Seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", t);
  return buf;
}

// Counts the goals up to a time (the replay's check against the first play).
class GoalCounter : public match::MatchObserver {
 public:
  void OnGoal(double time_s, TeamColor /*scorer*/, Vec2 /*ball*/) override {
    times.push_back(time_s);
  }
  std::vector<double> times;
};

}  // namespace

void AddMatchCommand(CLI::App& app, Handler* run) {
  auto a = std::make_shared<MatchArgs>();
  CLI::App* c = app.add_subcommand("match", "Play one match (home = yellow) and report it");
  // A repeated option takes its last value, so the bootstrap's defaults can be overridden.
  c->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  // Values given on the command line are kept apart and applied over the config file.
  auto cli = std::make_shared<match::MatchOptions>();
  auto* o_home = AddChoiceOption(c, "--home", &cli->yellow_controller, "home (yellow) controller");
  auto* o_away = AddChoiceOption(c, "--away", &cli->blue_controller, "away (blue) controller");
  auto* o_seed = c->add_option("--seed", a->seed, "match seed (default 1)")->check(SeedCheck());
  auto* o_dur = c->add_option("--duration", cli->duration_s, "simulated seconds (default 300)")
                    ->check(Within(0.001, 86400.0));
  auto* o_mode = AddChoiceOption(c, "--mode", &cli->mode, "observation source");
  auto* o_lat = c->add_option("--latency-ms", cli->latency_ms, "actuation latency (default 35)")
                    ->check(Within(0, 2000));
  auto* o_pred = AddChoiceOption(c, "--predictor", &cli->predictor, "ball filter");
  auto* o_cal = AddChoiceOption(c, "--calibration", &cli->calib_model, "image -> world model");
  c->add_flag("--json", a->json, "print one JSON object");
  c->add_option("--log", a->log, "trajectory CSV, one row per frame");
  c->add_option("--plot", a->plot,
                "match plot PNG: the ball's occupancy and the 20 s before each of the first six "
                "goals; with --plot-range one orbit panel (the paper's Figure 5)");
  c->add_option("--plot-range", a->plot_range, "plot only t0:t1 seconds, as one orbit panel");
  c->add_option("--record", a->record,
                "video of the frames with overlay, labels and legend (.avi MJPG, .mp4); not for "
                "detect --video (use --record-raw)");
  c->add_option("--record-range", a->record_range,
                "record only t0:t1 seconds, or 'goals': the 20 s around the first two goals "
                "(the match is played, then replayed up to the window; no goal: the first 20 s)");
  c->add_option("--record-raw", a->record_raw,
                "video of the raw camera frames, no overlay (.avi/.mkv; vision mode): frame k "
                "is row k of --log");
  AddChoiceOption(
      c, "--raw-codec", &a->raw_codec,
      "codec of --record-raw (default ffv1: lossless, 21 % smaller than huffyuv, ~6x slower; "
      "docs/notes/video.md)");
  c->add_option("--config", a->config, "YAML match config (scenario schema, no expect)");
  c->add_option("--camera", a->camera,
                "camera YAML, the keys of a camera: block; each key it sets wins over the "
                "config's (docs/notes/camera.md)");
  auto ctl = std::make_shared<ControllerArgs>();
  AddControllerOptions(c, ctl.get());
  auto pat = std::make_shared<PatternArgs>();
  AddPatternOptions(c, pat.get());
  c->add_flag("--check-invariants", a->check_invariants,
              "check finiteness, containment, overlaps, wheel limits, score and vision ids every "
              "frame (docs/RELIABILITY.md); exit 1 on a violation");
  c->add_flag("--rule-stats", a->rule_stats,
              "report each fuzzy rule's share of the activation (JSON: rule_stats)");
  c->add_flag("--strict", a->strict,
              "exit 3 on a plausibility warning (vision found rates; the record is written)");
  c->callback([=] {
    *run = [=]() -> int {
      match::MatchOptions opt = a->opt;
      std::uint64_t seed = a->seed;
      std::optional<std::uint64_t> config_hash;
      if (!a->config.empty()) {
        const io::MatchConfigFile f = io::LoadMatchConfigFile(a->config);
        opt = f.options;
        config_hash = f.content_hash;
        if (f.seed && !o_seed->count()) seed = *f.seed;
      }
      // Command-line options given explicitly win over the config file.
      if (o_home->count()) opt.yellow_controller = cli->yellow_controller;
      if (o_away->count()) opt.blue_controller = cli->blue_controller;
      if (o_dur->count()) opt.duration_s = cli->duration_s;
      if (o_mode->count()) opt.mode = cli->mode;
      if (o_lat->count()) opt.latency_ms = cli->latency_ms;
      if (o_pred->count()) opt.predictor = cli->predictor;
      if (o_cal->count()) opt.calib_model = cli->calib_model;
      if (!a->camera.empty()) opt.camera.MergeFrom(io::LoadCameraFile(a->camera));
      ApplyControllerOptions(*ctl, o_home->count() > 0, o_away->count() > 0, &opt);
      opt.patterns = ApplyPatternOptions(*pat, opt.patterns);
      match::MatchConfig cfg = WithPatternFiles(*pat, [&] { return match::BuildMatchConfig(opt); });
      cfg.collect_rule_stats = a->rule_stats;

      std::vector<std::string> inputs = ControllerInputs(*ctl);
      inputs.push_back(a->config);
      inputs.push_back(a->camera);
      for (const std::string& f : PatternInputs(*pat)) inputs.push_back(f);
      io::CheckOutputPath("--log", a->log, inputs);
      io::CheckOutputPath("--plot", a->plot, inputs, /*image=*/true);
      io::CheckOutputPath("--record", a->record, inputs);
      io::CheckOutputPath("--record-raw", a->record_raw, inputs);
      io::CheckDistinctOutputs({{"--log", a->log},
                                {"--plot", a->plot},
                                {"--record", a->record},
                                {"--record-raw", a->record_raw}});
      if (!a->record_raw.empty() && opt.mode != match::Mode::kVision) {
        throw io::ConfigError("--record-raw " + a->record_raw + ": needs --mode vision");
      }
      if (!a->plot_range.empty() && a->plot.empty()) {
        throw io::ConfigError("--plot-range applies to --plot only");
      }
      if (!a->record_range.empty() && a->record.empty()) {
        throw io::ConfigError("--record-range applies to --record only");
      }
      const auto [t0, t1] = ParseRange(a->plot_range, "--plot-range", opt.duration_s);
      const bool around_goals = a->record_range == "goals";
      const auto [r0, r1] = ParseRange(around_goals ? std::string() : a->record_range,
                                       "--record-range", opt.duration_s);
      match::ObserverList observers;
      std::unique_ptr<report::TrajectoryRecorder> traj;
      if (!a->log.empty() || !a->plot.empty()) {
        traj = std::make_unique<report::TrajectoryRecorder>();
        observers.Add(traj.get());
      }
      std::optional<bench::InvariantChecker> check;
      if (a->check_invariants) observers.Add(&check.emplace(cfg.sim));
      std::unique_ptr<report::VideoRecorder> video;
      if (!a->record.empty()) {
        const cv::Size size = opt.mode == match::Mode::kVision
                                  ? cv::Size(cfg.camera.model.width_px, cfg.camera.model.height_px)
                                  : cv::Size();
        video = std::make_unique<report::VideoRecorder>(
            a->record, size, cfg.sim.field, cfg.sim.robot, cfg.sim.ball, 1000.0 / opt.period_ms);
        video->SetTimeRange(r0, r1);
        // Around the goals: played first without it, then replayed into the video.
        if (!around_goals) observers.Add(video.get());
      }
      std::unique_ptr<report::RawVideoRecorder> raw;
      if (!a->record_raw.empty()) {
        raw = std::make_unique<report::RawVideoRecorder>(
            a->record_raw, cv::Size(cfg.camera.model.width_px, cfg.camera.model.height_px),
            a->raw_codec, 1000.0 / opt.period_ms);
        observers.Add(raw.get());
      }
      io::Record rec;
      rec.run = io::RunJson(opt, seed, 1, config_hash);
      rec.result = match::RunMatch(cfg, seed, observers.empty() ? nullptr : &observers);
      const match::MatchResult& r = rec.result;
      if (video && around_goals) {
        // Same seed, same match: replayed only up to the end of the window.
        const std::vector<double> goals = GoalTimes(r);
        const auto windows = report::GoalWindows(goals, opt.duration_s);
        std::string say = "--record-range goals: recording";
        for (const auto& [w0, w1] : windows) say += " " + Seconds(w0) + ":" + Seconds(w1);
        say += goals.empty() ? " s (no goal in the match: its first seconds)"
                             : " s (first goals at " + Seconds(goals[0]) +
                                   (goals.size() > 1 ? " and " + Seconds(goals[1]) : "") + " s)";
        std::fprintf(stderr, "%s\n", say.c_str());
        video->SetTimeRanges(windows);
        GoalCounter replayed;
        match::ObserverList replay;
        replay.Add(video.get());
        replay.Add(&replayed);
        match::MatchRunner runner(cfg, seed, &replay);
        const double stop = windows.back().second;
        while (!runner.done() && TickToSeconds(runner.world().tick) <= stop) {
          runner.Sense();
          runner.Advance();
        }
        for (std::size_t k = 0; k < replayed.times.size(); ++k) {
          if (k >= goals.size() || replayed.times[k] != goals[k]) {
            throw std::runtime_error("--record-range goals: the replay differs from the match");
          }
        }
      }
      if (video) video->Close();
      if (raw) raw->Close();
      if (traj && !a->log.empty()) report::WriteTrajectoryCsv(a->log, *traj);
      if (traj && !a->plot.empty()) {
        const std::string title = std::string("yellow ") + ChoiceName(opt.yellow_controller) + " " +
                                  std::to_string(r.home.goals) + " : " +
                                  std::to_string(r.away.goals) + " blue " +
                                  ChoiceName(opt.blue_controller) + "  (seed " +
                                  std::to_string(seed) + ", " + ChoiceName(opt.mode) + ")";
        // A window is one orbit panel; the whole match, its goals and the ball's occupancy.
        io::WriteImage(a->plot, a->plot_range.empty()
                                    ? report::DrawMatchPlot(*traj, cfg.sim.field, cfg.sim.robot,
                                                            cfg.sim.ball, title)
                                    : report::DrawOrbitPlot(*traj, cfg.sim.field, cfg.sim.robot,
                                                            cfg.sim.ball, title, t0, t1));
      }
      if (a->json) {
        std::cout << io::ToJson(rec).dump(2) << "\n";
      } else {
        std::cout << io::HumanSummary(r);
        for (int team = 0; team < 2; ++team) {
          if (r.rule_stats[team].empty()) continue;
          std::cout << "  rule activation shares (" << TeamName(static_cast<TeamColor>(team))
                    << "):\n";
          for (const auto& s : r.rule_stats[team]) {
            std::printf("    %6.2f %%  %s\n", 100.0 * s.activation_share, s.rule.c_str());
          }
        }
      }
      for (const std::string& w : r.warnings)
        std::fprintf(stderr, "match: warning: %s\n", w.c_str());
      if (check) {
        std::fprintf(stderr, "invariants: %ld violations in %ld frames\n", check->count(),
                     check->frames());
        for (const std::string& v : check->violations()) std::fprintf(stderr, "  %s\n", v.c_str());
        if (check->count() > 0) return 1;
      }
      return a->strict && !r.warnings.empty() ? 3 : 0;
    };
  });
}

}  // namespace sb::tools
