#pragma once
// The closed loop: sim -> camera -> vision -> predictor -> controller -> sim,
// every T = 35 ms, with an actuation latency. One call runs one match.

#include <cstdint>
#include <string>

#include <memory>

#include "controller/motion.h"
#include "controller/strategy.h"
#include "match/assets.h"
#include "match/observer.h"
#include "match/options.h"
#include "match/result.h"
#include "sim/camera/config.h"
#include "sim/sim.h"
#include "vision/detections.h"
#include "vision/predict/ball_filter.h"

namespace sb::match {

/// Seed streams derived from a match seed (Derive(seed, stream)). The physics has
/// no random element, so it has no stream.
enum SeedStream : std::uint64_t {
  kCameraSeedStream = 2,      ///< the renderer's noise, flicker, drops
  kTruthNoiseSeedStream = 3,  ///< truth-mode measurement noise
  kFaultSeedStream = 4,       ///< injected faults (drop bursts)
  kSlipSeedStream = 5,        ///< injected wheel-slip bursts
  kLatencySeedStream = 6,     ///< injected latency spikes
};

/// Every module's configuration for one match, consistent with each other
/// (one field geometry, one period). Build with BuildMatchConfig.
struct MatchConfig {
  MatchOptions options;                 ///< match-level options
  sim::SimConfig sim;                   ///< physics and referee
  camera::CameraConfig camera;          ///< renderer (vision mode)
  vision::VisionConfig vision;          ///< vision pipeline (vision mode)
  predict::PredictorConfig predictor;   ///< ball predictor
  controller::StrategyConfig strategy;  ///< both teams' strategy
  controller::MotionLimits limits;      ///< motion controller limits
  bool collect_rule_stats = false;      ///< fill MatchResult::rule_stats (fuzzy teams)
  /// Optional (vision mode): where the static scene, calibration and colour table
  /// come from, shared with other matches; null builds them for this match alone.
  std::shared_ptr<VisionAssetsCache> assets;
  /// Vision mode: render only the tiles the vision will read while it tracks
  /// (same detections as full frames; false renders every frame whole).
  bool windowed_render = true;
};

/// Defaults of every module with the options applied (camera overrides,
/// referee timing, period, latency). Throws std::invalid_argument on bad options.
MatchConfig BuildMatchConfig(const MatchOptions& options);

/// The camera of `config` as the faults leave it at `time_s` (light step, camera bump);
/// the camera the vision was calibrated for is config.camera.
camera::CameraConfig FaultedCamera(const MatchConfig& config, double time_s);

/// The world at the start of the match (kickoff or the scenario's placement).
WorldState InitialWorld(const MatchConfig& config);

/// Runs one match to its end. Deterministic in (config, seed) except
/// result.timing. `observer` (optional) sees every frame.
MatchResult RunMatch(const MatchConfig& config, std::uint64_t seed,
                     MatchObserver* observer = nullptr);

}  // namespace sb::match
