#include "bench/drill.h"

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "bench/parallel.h"
#include "bench/progress.h"
#include "common/angle.h"
#include "common/rng.h"
#include "match/match.h"

namespace sb::bench {

std::vector<DrillEntry> PaperEntries() {
  return {{"fuzzy", ControllerKind::kFuzzy, {}},
          {"proportional", ControllerKind::kProportional, {}}};
}

MatchOptions DrillTrialOptions(const DrillOptions& d, int k, const DrillEntry& entry) {
  Rng rng(Derive(d.seed, 0x6472696c6cull + static_cast<std::uint64_t>(k)));
  MatchOptions o = d.base;
  o.mode = d.mode;
  o.duration_s = d.time_limit_s;
  o.two_halves = false;
  o.referee = true;
  o.yellow_defends_left = true;  // yellow attacks +x
  o.yellow_controller = entry.kind;
  o.settings[0] = entry.settings;
  o.initial = {};
  o.initial.explicit_robots = true;
  match::RobotSetup r;
  r.id = {TeamColor::kYellow, 1};
  r.pose = {Uniform(rng, -0.55, 0.25), Uniform(rng, -0.45, 0.45), Uniform(rng, -kPi, kPi)};
  Vec2 ball;
  do {
    ball = {Uniform(rng, -0.25, 0.45), Uniform(rng, -0.45, 0.45)};
  } while (Norm(ball - Vec2{r.pose.x, r.pose.y}) < 0.15);
  const double speed = Uniform(rng, 0.1, 0.6), dir = Uniform(rng, -kPi, kPi);
  o.initial.robots.push_back(r);
  o.initial.ball = BallState{ball, {speed * std::cos(dir), speed * std::sin(dir)}};
  return o;
}

std::vector<DrillResult> RunDrill(const DrillOptions& d) {
  if (d.trials < 1) throw std::invalid_argument("drill: trials must be >= 1");
  std::vector<DrillResult> out;
  const int nc = static_cast<int>(d.entries.size());
  ProgressLine progress(d.trials * nc, "drill trials");
  // Vision-mode trials share one static scene, calibration and colour table.
  const auto assets = std::make_shared<match::VisionAssetsCache>();
  auto run = [&](int item) {
    const int c = item / d.trials, k = item % d.trials;
    match::MatchConfig cfg = match::BuildMatchConfig(DrillTrialOptions(d, k, d.entries[c]));
    cfg.assets = assets;
    match::MatchResult r =
        match::RunMatch(cfg, Derive(d.seed, 0x747269616cull + static_cast<std::uint64_t>(k)));
    progress.Tick();
    return r;
  };
  const auto results = RunParallel<match::MatchResult>(d.trials * nc, d.jobs, run,
                                                       [](int, const match::MatchResult&) {});
  progress.Finish();
  for (int c = 0; c < nc; ++c) {
    DrillResult dr;
    dr.label = d.entries[c].label;
    dr.trials = d.trials;
    std::vector<double> times;
    for (int k = 0; k < d.trials; ++k) {
      const match::MatchResult& r = results[c * d.trials + k];
      // Only the first goal counts: an own goal first is a failure.
      std::optional<double> t;
      if (!r.goals.empty() && r.goals[0].scorer == TeamColor::kYellow) t = r.goals[0].time_s;
      dr.success.push_back(t.has_value());
      if (t) {
        ++dr.goals;
        times.push_back(*t);
      }
    }
    dr.rate = Wilson(dr.goals, dr.trials);
    if (!times.empty()) dr.time_to_goal_s = MeanConfidence(times);
    out.push_back(dr);
  }
  return out;
}

nlohmann::ordered_json DrillJson(const std::vector<DrillResult>& r) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  auto rnd = [](double v) { return std::round(v * 1e6) / 1e6; };
  for (const auto& d : r) {
    j.push_back({{"controller", d.label},
                 {"trials", d.trials},
                 {"goals", d.goals},
                 {"success_rate", rnd(d.rate.estimate)},
                 {"wilson95", {rnd(d.rate.lo), rnd(d.rate.hi)}},
                 {"time_to_goal_s_mean", rnd(d.time_to_goal_s.mean)}});
  }
  nlohmann::ordered_json out = {{"drill", "shoot"}, {"controllers", j}};
  if (r.size() >= 2 && r[0].trials == r[1].trials) {
    std::vector<double> a, b;
    for (int k = 0; k < r[0].trials; ++k) {
      a.push_back(r[0].success[k] ? 1.0 : 0.0);
      b.push_back(r[1].success[k] ? 1.0 : 0.0);
    }
    const MeanCi diff = PairedDifference(a, b);
    out["paired_difference"] = {{"first_minus_second", rnd(diff.mean)},
                                {"ci95", {rnd(diff.lo), rnd(diff.hi)}}};
  }
  return out;
}

}  // namespace sb::bench
