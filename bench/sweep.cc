#include "bench/sweep.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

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
  return s;
}

std::vector<SweepPoint> RunSweep(const SweepOptions& s) {
  std::vector<SweepPoint> out;
  for (double v : s.values) {
    BenchOptions b = s.bench;
    if (s.parameter == SweepParameter::kLatency) {
      b.match.latency_ms = static_cast<int>(std::lround(v));
    } else if (b.match.mode == match::Mode::kVision) {
      b.match.camera.noise_sigma = v;
    } else {
      b.match.truth_noise.pos_sigma_m = 1e-3 * v;
    }
    out.push_back({v, Summarize(RunBench(b))});
  }
  return out;
}

nlohmann::ordered_json SweepJson(const SweepOptions& s, const std::vector<SweepPoint>& points) {
  nlohmann::ordered_json j = {{"parameter", ChoiceName(s.parameter)},
                              {"points", nlohmann::ordered_json::array()}};
  for (const auto& p : points)
    j["points"].push_back({{"value", p.value}, {"summary", ToJson(p.summary)}});
  return j;
}

std::string SweepAxisLabel(const SweepOptions& s) {
  if (s.parameter == SweepParameter::kLatency) return "latency (ms)";
  return s.bench.match.mode == match::Mode::kVision ? "camera noise sigma (levels)"
                                                    : "measurement noise sigma (mm)";
}

}  // namespace sb::bench
