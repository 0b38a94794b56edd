#include "bench/posture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bench/parallel.h"
#include "bench/progress.h"
#include "common/angle.h"
#include "common/rng.h"
#include "controller/kinematic.h"
#include "match/match.h"

namespace sb::bench {
namespace {

// Watches the drill robot's true pose frame by frame.
class PostureWatch : public match::MatchObserver {
 public:
  PostureWatch(const PostureOptions& d, int robot, Pose2 target)
      : d_(d), robot_(robot), target_(target) {}
  void OnFrame(const match::FrameInfo& f) override {
    const Pose2& p = f.truth->robots[robot_].pose;
    pos_err_ = std::hypot(target_.x - p.x, target_.y - p.y);
    head_err_ = std::fabs(RadToDeg(WrapAngle(target_.theta - p.theta)));
    if (settled_) return;
    if (pos_err_ < d_.pos_tol_m && head_err_ < d_.heading_tol_deg) {
      if (inside_since_ < 0) inside_since_ = f.time_s;
      if (f.time_s - inside_since_ >= d_.settle_s - 1e-9) settled_ = true;
    } else {
      inside_since_ = -1.0;
    }
  }
  PostureTrial Result() const {
    return {settled_, settled_ ? inside_since_ : d_.time_limit_s, 1e3 * pos_err_, head_err_};
  }

 private:
  const PostureOptions& d_;
  int robot_;
  Pose2 target_;
  double inside_since_ = -1.0, pos_err_ = 0.0, head_err_ = 0.0;
  bool settled_ = false;
};

nlohmann::ordered_json Q(const std::vector<double>& x) {
  auto r = [](double v) { return std::round(v * 1e4) / 1e4; };
  const Interval p50 = QuantileInterval(x, 0.5), p90 = QuantileInterval(x, 0.9);
  return {{"p50", r(p50.estimate)},
          {"p90", r(p90.estimate)},
          {"p50_ci", {r(p50.lo), r(p50.hi)}},
          {"p90_ci", {r(p90.lo), r(p90.hi)}}};
}

}  // namespace

std::pair<Pose2, Pose2> PostureTrialPlacement(std::uint64_t seed, int k) {
  Rng rng(Derive(seed, 0x706f737475ull + static_cast<std::uint64_t>(k)));
  for (;;) {
    const Pose2 start{Uniform(rng, -0.65, 0.65), Uniform(rng, -0.55, 0.55),
                      Uniform(rng, -kPi, kPi)};
    const Pose2 target{Uniform(rng, -0.55, 0.55), Uniform(rng, -0.45, 0.45),
                       Uniform(rng, -kPi, kPi)};
    if (std::hypot(start.x - target.x, start.y - target.y) >= 0.10) return {start, target};
  }
}

PostureTrial RunPostureTrial(const PostureOptions& d, const DrillEntry& e, int k) {
  const auto [start, target] = PostureTrialPlacement(d.seed, k);
  if (d.plant == Plant::kKinematic) {
    const auto c = controller::MakeMotionController(e.kind, controller::MotionLimits{},
                                                    e.settings.rules ? &*e.settings.rules : nullptr,
                                                    e.settings.gains, e.settings.arrival);
    controller::KinematicConfig kc;
    kc.period_s = 1e-3 * d.base.period_ms;
    kc.timeout_s = d.time_limit_s;
    kc.pos_tol_m = d.pos_tol_m;
    kc.ang_tol_deg = d.heading_tol_deg;
    const controller::PostureRun r = controller::RunToPosture(*c, start, target, kc, d.settle_s);
    return {r.reached, r.reached ? r.time_s : d.time_limit_s, 1e3 * r.final_dist_m,
            r.final_err_deg};
  }
  match::MatchOptions o = d.base;
  o.duration_s = d.time_limit_s;
  o.referee = false;
  o.two_halves = false;
  o.yellow_controller = e.kind;
  o.settings[0] = e.settings;
  o.initial = {};
  o.initial.explicit_robots = true;
  o.initial.ball = BallState{{0.80, 0.0}, {0.0, 0.0}};  // parked inside a goal, out of the way
  match::RobotSetup r;
  r.id = {TeamColor::kYellow, 1};
  r.pose = start;
  r.goto_target = target;
  r.controller = e.kind;
  o.initial.robots.push_back(r);
  PostureWatch watch(d, RobotIndex(r.id), target);
  match::RunMatch(match::BuildMatchConfig(o),
                  Derive(d.seed, 0x6e6f697365ull + static_cast<std::uint64_t>(k)), &watch);
  return watch.Result();
}

std::vector<std::vector<PostureTrial>> RunPostureDrill(const PostureOptions& d) {
  if (d.trials < 1) throw std::invalid_argument("drill: trials must be >= 1");
  if (d.entries.empty()) throw std::invalid_argument("drill: no controllers");
  const int ne = static_cast<int>(d.entries.size());
  ProgressLine progress(d.trials * ne, "posture trials");
  auto run = [&](int item) {
    PostureTrial t = RunPostureTrial(d, d.entries[item / d.trials], item % d.trials);
    progress.Tick();
    return t;
  };
  const auto flat =
      RunParallel<PostureTrial>(d.trials * ne, d.jobs, run, [](int, const PostureTrial&) {});
  progress.Finish();
  std::vector<std::vector<PostureTrial>> out(ne);
  for (int e = 0; e < ne; ++e) {
    out[e].assign(flat.begin() + e * d.trials, flat.begin() + (e + 1) * d.trials);
  }
  return out;
}

nlohmann::ordered_json PostureJson(const PostureOptions& d,
                                   const std::vector<std::vector<PostureTrial>>& r) {
  auto rnd = [](double v) { return std::round(v * 1e4) / 1e4; };
  nlohmann::ordered_json j = {
      {"drill", "posture"},
      {"plant", ChoiceName(d.plant)},
      {"trials", d.trials},
      {"time_limit_s", d.time_limit_s},
      {"tolerance",
       {{"pos_m", d.pos_tol_m}, {"heading_deg", d.heading_tol_deg}, {"settle_s", d.settle_s}}}};
  std::vector<std::vector<double>> times(r.size());
  for (std::size_t e = 0; e < r.size(); ++e) {
    std::vector<double> pos, head;
    int ok = 0;
    for (const PostureTrial& t : r[e]) {
      times[e].push_back(t.time_s);
      pos.push_back(t.final_pos_err_mm);
      head.push_back(t.final_heading_err_deg);
      ok += t.reached ? 1 : 0;
    }
    const Interval w = Wilson(ok, static_cast<int>(r[e].size()));
    nlohmann::ordered_json ej = {
        {"controller", ChoiceName(d.entries[e].kind)},
        {"time_to_posture_s", Q(times[e])},
        {"success_rate", rnd(w.estimate)},
        {"success_wilson95", {rnd(w.lo), rnd(w.hi)}},
        {"final_position_error_mm",
         {{"p50", rnd(Quantile(pos, 0.5))}, {"p90", rnd(Quantile(pos, 0.9))}}},
        {"final_heading_error_deg",
         {{"p50", rnd(Quantile(head, 0.5))}, {"p90", rnd(Quantile(head, 0.9))}}}};
    j[d.entries[e].label] = ej;
  }
  if (r.size() >= 2) {
    const MeanCi diff = PairedDifference(times[0], times[1]);
    j["paired_difference_s"] = {{"first", d.entries[0].label},
                                {"second", d.entries[1].label},
                                {"mean", rnd(diff.mean)},
                                {"ci", {rnd(diff.lo), rnd(diff.hi)}}};
  }
  return j;
}

}  // namespace sb::bench
