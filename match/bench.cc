#include "match/bench.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "common/angle.h"
#include "common/rng.h"
#include "match/match.h"
#include "match/progress.h"

namespace sb::match {
namespace {

// Runs fn(0..n-1) on `jobs` threads; done(i, result) is called under a lock in
// index order. The first exception stops the remaining work and is rethrown.
template <typename Fn, typename Done>
std::vector<MatchResult> RunParallel(int n, int jobs, Fn fn, Done done) {
  std::vector<MatchResult> results(n);
  std::vector<bool> ready(n, false);
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mu;
  int flushed = 0;
  auto worker = [&] {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= n || failed.load()) return;
      try {
        MatchResult r = fn(i);
        std::lock_guard<std::mutex> lock(mu);
        results[i] = std::move(r);
        ready[i] = true;
        while (flushed < n && ready[flushed]) {
          done(flushed, results[flushed]);
          ++flushed;
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  const int t = std::max(1, std::min(jobs, n));
  std::vector<std::thread> threads;
  for (int k = 1; k < t; ++k) threads.emplace_back(worker);
  worker();
  for (auto& th : threads) th.join();
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace

std::uint64_t MatchSeed(std::uint64_t seed, std::int64_t index) {
  return Derive(seed, 0x6d61746368ull + static_cast<std::uint64_t>(index));
}

MatchOptions OptionsForMatch(const MatchOptions& base, std::int64_t index) {
  MatchOptions o = base;
  if (index % 2 == 1) {
    o.yellow_defends_left = !base.yellow_defends_left;
    o.initial.kicking_team = Opponent(base.initial.kicking_team);
  }
  return o;
}

std::vector<std::int64_t> ShardIndices(int matches, int shard, int count) {
  if (count < 1 || shard < 0 || shard >= count) throw std::invalid_argument("bad shard");
  std::vector<std::int64_t> out;
  for (std::int64_t i = shard; i < matches; i += count) out.push_back(i);
  return out;
}

std::vector<MatchResult> RunBench(const BenchOptions& b,
                                  const std::function<void(const MatchResult&)>& on_result) {
  if (b.matches < 1) throw std::invalid_argument("--matches must be >= 1");
  if (b.jobs < 1) throw std::invalid_argument("--jobs must be >= 1");
  const auto indices = ShardIndices(b.matches, b.shard_index, b.shard_count);
  ProgressLine progress(static_cast<int>(indices.size()));
  auto run = [&](int k) {
    const std::int64_t index = indices[k];
    const MatchOptions o = OptionsForMatch(b.match, index);
    MatchResult r = RunMatch(BuildMatchConfig(o), MatchSeed(b.seed, index));
    r.index = index;
    r.swapped = index % 2 == 1;
    std::ostringstream note;
    note << "last: " << r.home.goals << "-" << r.away.goals;
    progress.Tick(note.str());
    return r;
  };
  auto done = [&](int, const MatchResult& r) {
    if (on_result) on_result(r);
  };
  auto out = RunParallel(static_cast<int>(indices.size()), b.jobs, run, done);
  progress.Finish();
  return out;
}

MatchOptions DrillTrialOptions(const DrillOptions& d, int k, const std::string& controller) {
  Rng rng(Derive(d.seed, 0x6472696c6cull + static_cast<std::uint64_t>(k)));
  MatchOptions o = d.base;
  o.mode = d.mode;
  o.duration_s = d.time_limit_s;
  o.two_halves = false;
  o.referee = true;
  o.yellow_defends_left = true;  // yellow attacks +x
  o.yellow_controller = controller;
  o.initial = {};
  o.initial.kickoff = false;
  o.initial.explicit_robots = true;
  RobotSetup r;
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
  const int nc = static_cast<int>(d.controllers.size());
  ProgressLine progress(d.trials * nc, "drill trials");
  auto run = [&](int item) {
    const int c = item / d.trials, k = item % d.trials;
    MatchResult r = RunMatch(BuildMatchConfig(DrillTrialOptions(d, k, d.controllers[c])),
                             Derive(d.seed, 0x747269616cull + static_cast<std::uint64_t>(k)));
    progress.Tick();
    return r;
  };
  const auto results = RunParallel(d.trials * nc, d.jobs, run, [](int, const MatchResult&) {});
  progress.Finish();
  for (int c = 0; c < nc; ++c) {
    DrillResult dr;
    dr.controller = d.controllers[c];
    dr.trials = d.trials;
    std::vector<double> times;
    for (int k = 0; k < d.trials; ++k) {
      const MatchResult& r = results[c * d.trials + k];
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
    j.push_back({{"controller", d.controller},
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

SweepOptions ParseSweep(const std::string& spec, const BenchOptions& bench) {
  SweepOptions s;
  s.bench = bench;
  const auto eq = spec.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--sweep: expected name=v1,v2,...");
  s.parameter = spec.substr(0, eq);
  if (s.parameter != "noise" && s.parameter != "latency") {
    throw std::invalid_argument("--sweep: parameter must be noise or latency");
  }
  std::stringstream in(spec.substr(eq + 1));
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t pos = 0;
      const double v = std::stod(item, &pos);
      if (pos != item.size() || !std::isfinite(v) || v < 0) throw std::invalid_argument("");
      s.values.push_back(v);
    } catch (const std::exception&) {
      throw std::invalid_argument("--sweep: bad value '" + item + "'");
    }
  }
  if (s.values.empty()) throw std::invalid_argument("--sweep: no values");
  return s;
}

std::vector<SweepPoint> RunSweep(const SweepOptions& s) {
  std::vector<SweepPoint> out;
  for (double v : s.values) {
    BenchOptions b = s.bench;
    if (s.parameter == "latency") {
      b.match.latency_ms = static_cast<int>(std::lround(v));
    } else if (b.match.mode == Mode::kVision) {
      b.match.camera.noise_sigma = v;
    } else {
      b.match.truth_noise.pos_sigma_m = 1e-3 * v;
    }
    out.push_back({v, Summarize(RunBench(b))});
  }
  return out;
}

nlohmann::ordered_json SweepJson(const SweepOptions& s, const std::vector<SweepPoint>& points) {
  nlohmann::ordered_json j = {{"parameter", s.parameter},
                              {"points", nlohmann::ordered_json::array()}};
  for (const auto& p : points)
    j["points"].push_back({{"value", p.value}, {"summary", ToJson(p.summary)}});
  return j;
}

cv::Mat DrawSweepPlot(const SweepOptions& s, const std::vector<SweepPoint>& points) {
  const int w = 640, h = 420, l = 70, r = 20, t = 40, b = 60;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double xmax = 0, ymax = 0.5;
  for (const auto& p : points) {
    xmax = std::max(xmax, p.value);
    ymax = std::max({ymax, p.summary.home.goals_per_match.hi, p.summary.away.goals_per_match.hi});
  }
  if (xmax <= 0) xmax = 1;
  ymax *= 1.1;
  auto X = [&](double x) { return l + static_cast<int>((w - l - r) * x / xmax); };
  auto Y = [&](double y) { return h - b - static_cast<int>((h - t - b) * y / ymax); };
  cv::line(img, {l, h - b}, {w - r, h - b}, cv::Scalar(0, 0, 0), 1);
  cv::line(img, {l, h - b}, {l, t}, cv::Scalar(0, 0, 0), 1);
  for (int k = 0; k <= 5; ++k) {
    const double y = ymax * k / 5;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", y);
    cv::putText(img, buf, {8, Y(y) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  }
  for (const auto& p : points) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", p.value);
    cv::putText(img, buf, {X(p.value) - 8, h - b + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  const std::string xl = s.parameter == "latency"              ? "latency (ms)"
                         : s.bench.match.mode == Mode::kVision ? "camera noise sigma (levels)"
                                                               : "measurement noise sigma (mm)";
  cv::putText(img, xl, {w / 2 - 80, h - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::putText(img, "goals per match (95% CI)", {l, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  const cv::Scalar cols[2] = {cv::Scalar(0, 140, 230), cv::Scalar(200, 60, 0)};
  for (int side = 0; side < 2; ++side) {
    std::vector<cv::Point> line;
    for (const auto& p : points) {
      const MeanCi& m = side == 0 ? p.summary.home.goals_per_match : p.summary.away.goals_per_match;
      const int x = X(p.value) + (side == 0 ? -3 : 3);
      cv::line(img, {x, Y(m.lo)}, {x, Y(m.hi)}, cols[side], 1, cv::LINE_AA);
      line.emplace_back(x, Y(m.mean));
      cv::circle(img, line.back(), 4, cols[side], -1, cv::LINE_AA);
    }
    cv::polylines(img, line, false, cols[side], 2, cv::LINE_AA);
    const std::string name =
        points.empty() ? ""
                       : (side == 0 ? points[0].summary.home : points[0].summary.away).controller;
    cv::putText(img, (side == 0 ? "home " : "away ") + name, {w - 200, t + 20 * side + 10},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cols[side], 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace sb::match
