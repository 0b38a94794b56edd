#pragma once
// A deliberately simple, seeded robot driver for demos, stress tests and the
// physics benchmark: every robot chases the ball (with a random wander), so
// play is contact-heavy. It is not a controller: it reads ground truth.

#include <array>
#include <cstdint>

#include "common/rng.h"
#include "common/types.h"
#include "common/world_state.h"
#include "sim/sim.h"

namespace sb::sim {

/// Chase-the-ball wheel commands with a seeded random wander.
class DemoDriver {
 public:
  /// wander in [0, 1]: 0 = pure chase, 1 = pure random walk. Commands are
  /// recomputed every period_ticks (35 = the paper's control period) and held
  /// in between, as a real control loop would.
  DemoDriver(const SimConfig& config, std::uint64_t seed, double wander = 0.3,
             std::int64_t period_ticks = 35);
  /// Commands for this tick (indexed by RobotIndex); the wander changes every 210 ms.
  const std::array<WheelCommand, kNumRobots>& Commands(const WorldState& s);

 private:
  void Update(const WorldState& s);

  RobotParams robot_;
  double wander_;
  std::int64_t period_ticks_;
  Rng rng_;
  std::int64_t next_update_ = 0;
  std::int64_t last_tick_ = -1;
  int updates_ = 0;
  std::array<WheelCommand, kNumRobots> random_{};
  std::array<WheelCommand, kNumRobots> out_{};
};

}  // namespace sb::sim
