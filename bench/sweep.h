#pragma once
// Parameter sweeps: the goal-rate benchmark at each value of camera noise or
// latency.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench.h"
#include "bench/summary.h"

namespace sb::bench {

/// What a sweep varies.
enum class SweepParameter {
  kNoise,    ///< camera noise sigma (vision) or measurement noise in mm (truth)
  kLatency,  ///< actuation latency, ms
};

/// A parameter sweep: the benchmark at each value of camera noise or latency.
struct SweepOptions {
  BenchOptions bench;                                 ///< the benchmark at each point
  SweepParameter parameter = SweepParameter::kNoise;  ///< what varies
  std::vector<double> values;  ///< noise: camera sigma (vision) or mm (truth); latency: ms
};

/// One point of a sweep.
struct SweepPoint {
  double value = 0.0;    ///< parameter value
  BenchSummary summary;  ///< benchmark summary there
};

/// Parses "noise=0,1,2,4" / "latency=35,70"; throws std::invalid_argument.
SweepOptions ParseSweep(const std::string& spec, const BenchOptions& bench);

/// Runs the sweep.
std::vector<SweepPoint> RunSweep(const SweepOptions& s);

/// The axis label of the swept parameter ("latency (ms)", ...).
std::string SweepAxisLabel(const SweepOptions& s);

/// JSON of a sweep.
nlohmann::ordered_json SweepJson(const SweepOptions& s, const std::vector<SweepPoint>& points);

}  // namespace sb::bench

/// Names of the sweep parameters ("noise", "latency").
template <>
struct sb::ChoiceTable<sb::bench::SweepParameter> {
  static constexpr std::array<std::pair<bench::SweepParameter, const char*>, 2> kNames{
      {{bench::SweepParameter::kNoise, "noise"}, {bench::SweepParameter::kLatency, "latency"}}};
};
