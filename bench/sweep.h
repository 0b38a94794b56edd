#pragma once
// Parameter sweeps: the goal-rate benchmark at each value of camera noise, latency,
// frame-drop rate, camera bump or lighting step, with the vision's error at each.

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
  kDrop,     ///< probability a frame is dropped (camera drop_rate, or truth_noise.drop_rate)
  kBump,     ///< camera bump: picture shift right in px, no recalibration (faults.camera_bump)
  kLight,    ///< lighting step: factor on the camera's light gain (faults.light_step)
};

/// A parameter sweep: the benchmark at each value of camera noise or latency.
struct SweepOptions {
  BenchOptions bench;                                 ///< the benchmark at each point
  SweepParameter parameter = SweepParameter::kNoise;  ///< what varies
  std::vector<double> values;  ///< noise: camera sigma (vision) or mm (truth); latency: ms
};

/// The options of one sweep point: the bench's with the parameter set to `value`. A bump or
/// light step keeps the config's at_s (and for a bump its other terms); else from the start.
BenchOptions SweepPointOptions(const SweepOptions& s, double value);

/// One point of a sweep.
struct SweepPoint {
  double value = 0.0;             ///< parameter value
  BenchSummary summary;           ///< benchmark summary there
  MeanCi ball_rmse_mm;            ///< per-match vision ball error (RMS, mm), t-interval
  MeanCi robot_rmse_mm;           ///< per-match vision robot error (RMS, mm)
  double ball_found_rate = 0.0;   ///< mean share of processed frames with the ball found
  double robots_per_frame = 0.0;  ///< mean robot detections per control frame (6: all)
  double coasting_share = 0.0;    ///< mean share of frames the ball predictor coasted
};

/// Parses "noise=0,1,2,4" / "latency=35,70" / "drop=0,0.1" / "bump=0,4" / "light=1,0.5";
/// throws std::invalid_argument for a bad spec or value, and for bump or light outside
/// vision mode (they change the camera's frames only: every point would be the same).
SweepOptions ParseSweep(const std::string& spec, const BenchOptions& bench);

/// Runs the sweep.
std::vector<SweepPoint> RunSweep(const SweepOptions& s);

/// The axis label of the swept parameter ("latency (ms)", ...).
std::string SweepAxisLabel(const SweepOptions& s);

/// JSON of a sweep.
nlohmann::ordered_json SweepJson(const SweepOptions& s, const std::vector<SweepPoint>& points);

}  // namespace sb::bench

/// Names of the sweep parameters ("noise", "latency", "drop", "bump", "light").
template <>
struct sb::ChoiceTable<sb::bench::SweepParameter> {
  static constexpr std::array<std::pair<bench::SweepParameter, const char*>, 5> kNames{
      {{bench::SweepParameter::kNoise, "noise"},
       {bench::SweepParameter::kLatency, "latency"},
       {bench::SweepParameter::kDrop, "drop"},
       {bench::SweepParameter::kBump, "bump"},
       {bench::SweepParameter::kLight, "light"}}};
};
