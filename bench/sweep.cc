#include "bench/sweep.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bench/summary.h"

namespace sb::bench {

SweepOptions ParseSweep(const std::string& spec, const BenchOptions& bench) {
  SweepOptions s;
  s.bench = bench;
  const auto eq = spec.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--sweep: expected name=v1,v2,...");
  s.parameter = ParseChoice<SweepParameter>(spec.substr(0, eq), "--sweep");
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
  for (double v : s.values) SweepPointOptions(s, v);  // every point valid before any runs
  // A bump or light step changes the rendered frames only (match.cc re-renders the
  // camera in vision mode): in truth mode every point would be the same bench.
  const bool camera_only =
      s.parameter == SweepParameter::kBump || s.parameter == SweepParameter::kLight;
  if (camera_only && bench.match.mode != match::Mode::kVision) {
    throw std::invalid_argument(std::string("--sweep ") + ChoiceName(s.parameter) +
                                " acts only in --mode vision (this bench is in " +
                                ChoiceName(bench.match.mode) + " mode)");
  }
  return s;
}

BenchOptions SweepPointOptions(const SweepOptions& s, double v) {
  BenchOptions b = s.bench;
  const bool vision = b.match.mode == match::Mode::kVision;
  match::Faults& f = b.match.faults;
  switch (s.parameter) {
    case SweepParameter::kLatency:
      b.match.latency_ms = static_cast<int>(std::lround(v));
      break;
    case SweepParameter::kNoise:
      if (vision) {
        b.match.camera.noise_sigma = v;
      } else {
        b.match.truth_noise.pos_sigma_m = 1e-3 * v;
      }
      break;
    case SweepParameter::kDrop:
      if (vision) {
        b.match.camera.drop_rate = v;
      } else {
        b.match.truth_noise.drop_rate = v;
      }
      break;
    case SweepParameter::kBump: {
      match::CameraBump bump = f.camera_bump.value_or(match::CameraBump{});
      bump.du_px = v;
      f.camera_bump = bump;
      break;
    }
    case SweepParameter::kLight: {
      match::LightStep step = f.light_step.value_or(match::LightStep{});
      step.gain = v;
      f.light_step = step;
      break;
    }
  }
  match::Validate(b.match);
  return b;
}

std::vector<SweepPoint> RunSweep(const SweepOptions& s) {
  std::vector<SweepPoint> out;
  for (double v : s.values) SweepPointOptions(s, v);  // every point valid before any runs
  for (double v : s.values) {
    const BenchOptions b = SweepPointOptions(s, v);
    std::vector<match::MatchResult> results;
    std::vector<double> ball, robot;
    double found = 0.0, coast = 0.0, robots = 0.0;
    for (match::MatchResult& m : RunBench(b)) {
      ball.push_back(m.vision.ball_mm.rmse);
      robot.push_back(m.vision.robot_mm.rmse);
      found += m.vision.ball_found_rate;
      robots += m.frames > 0 ? static_cast<double>(m.vision.robot_mm.n) / m.frames : 0.0;
      coast += m.frames > 0 ? static_cast<double>(m.coasting_frames) / m.frames : 0.0;
      results.push_back(std::move(m));
    }
    SweepPoint p;
    p.value = v;
    p.summary = Summarize(results);
    p.ball_rmse_mm = ForReport(MeanConfidence(ball));
    p.robot_rmse_mm = ForReport(MeanConfidence(robot));
    const double n = std::max<std::size_t>(1, results.size());
    p.ball_found_rate = found / n;
    p.coasting_share = coast / n;
    p.robots_per_frame = robots / n;
    out.push_back(std::move(p));
  }
  return out;
}

nlohmann::ordered_json SweepJson(const SweepOptions& s, const std::vector<SweepPoint>& points) {
  nlohmann::ordered_json j = {{"parameter", ChoiceName(s.parameter)},
                              {"points", nlohmann::ordered_json::array()}};
  const auto ci = [](const MeanCi& m) {
    nlohmann::ordered_json j = {{"mean", m.mean}, {"ci95", nullptr}};
    SetCi95(m, &j);
    return j;
  };
  for (const auto& p : points) {
    j["points"].push_back({{"value", p.value},
                           {"summary", ToJson(p.summary)},
                           {"vision",
                            {{"ball_rmse_mm", ci(p.ball_rmse_mm)},
                             {"robot_rmse_mm", ci(p.robot_rmse_mm)},
                             {"ball_found_rate", p.ball_found_rate},
                             {"robots_per_frame", p.robots_per_frame},
                             {"coasting_share", p.coasting_share}}}});
  }
  return j;
}

std::string SweepAxisLabel(const SweepOptions& s) {
  if (s.parameter == SweepParameter::kLatency) return "latency (ms)";
  if (s.parameter == SweepParameter::kDrop) return "frame drop rate";
  if (s.parameter == SweepParameter::kBump) return "camera bump (px, not recalibrated)";
  if (s.parameter == SweepParameter::kLight) return "light gain after the step (x)";
  return s.bench.match.mode == match::Mode::kVision ? "camera noise sigma (levels)"
                                                    : "measurement noise sigma (mm)";
}

}  // namespace sb::bench
