#pragma once
// `soccerbench tune`: a derivative-free optimiser (NLopt BOBYQA) over one
// controller's parameters, so that neither controller is hand-tuned against the
// other. Both controllers get the same budget (objective evaluations) on the same
// training seeds; the result is scored on held-out seeds the optimiser never saw.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bench/posture.h"
#include "controller/fuzzy_shape.h"
#include "match/options.h"

namespace sb::bench {

/// What the optimiser minimises.
enum class TuneObjective {
  kPosture,  ///< mean time to posture (failures at the limit), posture drill
  kShoot,    ///< 1 - success rate of the shooting drill
  kGoals,    ///< minus the paired goal difference against the paper-gains opponent
};

/// One tuned parameter and its box.
struct TuneParameter {
  std::string name;    ///< "k_d", "near_full_cm", ...
  double lo = 0.0;     ///< lower bound
  double hi = 0.0;     ///< upper bound
  double start = 0.0;  ///< the paper's value, where the search starts
};

/// The parameters of a controller kind, the same number for both (equal freedom): the
/// task's arrival radius, k_d, k_a (k_theta), k_a_turn, then two shape parameters: fuzzy,
/// the theta_r and theta_t partitions' side nodes; proportional, its creep floor.
std::vector<TuneParameter> TuneParameters(match::ControllerKind kind);

/// Settings from a parameter vector (in TuneParameters order); fuzzy ones carry the
/// reshaped shipped rule base.
match::ControllerSettings SettingsFromParameters(match::ControllerKind kind,
                                                 const std::vector<double>& x);

/// A tuning run.
struct TuneOptions {
  match::ControllerKind kind = match::ControllerKind::kFuzzy;  ///< what is tuned
  TuneObjective objective = TuneObjective::kPosture;           ///< what is minimised
  Plant plant = Plant::kDynamic;  ///< posture objective: where the robot moves
  int budget = 200;               ///< objective evaluations (the same for every kind)
  int jobs = 1;                   ///< threads for the trials of one evaluation
  std::uint64_t seed = 1;         ///< training seeds; held-out seeds derive from it apart
  int train_trials = 40;          ///< trials (or matches) per evaluation
  int test_trials = 200;          ///< held-out trials (or matches) for the final score
  match::MatchOptions base;       ///< latency, noise, mode, duration (goals objective)
};

/// The outcome.
struct TuneResult {
  std::vector<TuneParameter> parameters;   ///< names and boxes
  std::vector<double> best;                ///< the best parameter vector found
  match::ControllerSettings settings;      ///< settings of `best`
  int evaluations = 0;                     ///< objective evaluations spent
  double train_start = 0, train_best = 0;  ///< objective on the training seeds
  double test_start = 0, test_best = 0;    ///< objective on the held-out seeds
  std::string stop_reason;                 ///< NLopt's
};

/// Called after each evaluation: (evaluations so far, value, best so far).
using TuneProgress = std::function<void(int, double, double)>;

/// The objective at `settings` on `trials` trials from `seed` (lower is better).
double TuneObjectiveValue(const TuneOptions& t, const match::ControllerSettings& settings,
                          std::uint64_t seed, int trials);

/// Runs the optimiser.
TuneResult RunTune(const TuneOptions& t, const TuneProgress& progress = {});

}  // namespace sb::bench

/// Names of the tuning objectives ("posture", "shoot", "goals").
template <>
struct sb::ChoiceTable<sb::bench::TuneObjective> {
  static constexpr std::array<std::pair<bench::TuneObjective, const char*>, 3> kNames{
      {{bench::TuneObjective::kPosture, "posture"},
       {bench::TuneObjective::kShoot, "shoot"},
       {bench::TuneObjective::kGoals, "goals"}}};
};
