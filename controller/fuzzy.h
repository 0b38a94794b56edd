#pragma once
// The paper's proposed controller: forward, backward and turning sub-controllers (eqs. 7-16)
// blended by a Takagi-Sugeno rule base evaluated with fuzzylite.

#include <array>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "controller/arrival.h"
#include "controller/motion.h"

namespace fl {
class Engine;
class InputVariable;
class OutputVariable;
class Constant;
}  // namespace fl

namespace sb::controller {

/// Which sub-controller a rule selects.
enum class SubController { kForward = 0, kBackward = 1, kTurn = 2 };

/// The fuzzy inputs in the rule base's frame (see controller/fuzzy_shoot.fll).
struct FuzzyInputs {
  double distance_cm = 0.0;  ///< Euclidean distance to the target
  double theta_r_deg = 0.0;  ///< wrap(robot heading - desired heading)
  double theta_t_deg = 0.0;  ///< wrap(bearing robot->target - robot heading): eq. (9)'s error
};

/// Everything one evaluation produced (for tests, overlays and logs).
struct FuzzyDetail {
  FuzzyInputs inputs;                    ///< the crisp inputs
  std::array<WheelSpeedsCmps, 3> sub{};  ///< sub-controller outputs, by SubController
  std::array<double, 3> weight{};        ///< summed rule activation, by SubController
  std::vector<double> rule_activation;   ///< per rule, in file order
  WheelSpeedsCmps blended;               ///< engine output, cm/s, saturated
  WheelCommand command;                  ///< the same in m/s
};

/// One rule's share of the total activation over the calls so far.
struct RuleShare {
  std::string rule;         ///< the rule as written in the rule base
  double activation_share;  ///< its summed activation / all rules' summed activation
};

/// Fuzzy motion controller. Each instance owns one fuzzylite engine, built once; Drive()
/// only overwrites the Constant output terms and the inputs, then calls process(). The
/// engine is mutable state behind a const interface, so a mutex serialises calls: safe from
/// several threads, but give each thread its own controller for throughput.
class FuzzyController : public MotionController {
 public:
  /// Builds from rule-base text. source_name names it in errors; is_fis selects the MATLAB
  /// importer. Throws std::invalid_argument "<source_name>: <reason>" if the text does not
  /// parse or lacks inputs distance/theta_r/theta_t or outputs left/right with Constant terms
  /// forward/backward/turn. Under the task's arrival the distance terms Near and Far (Ramp
  /// terms) move to [arrival.radius_cm, radius + gains.near_band_cm], so the rule base's
  /// Near follows the task's radius; under ArrivalRule::kController they stay as written.
  FuzzyController(const MotionLimits& limits, const MotionGains& gains, const std::string& text,
                  const std::string& source_name, bool is_fis, const Arrival& arrival = Arrival{});
  ~FuzzyController() override;
  FuzzyController(const FuzzyController&) = delete;
  FuzzyController& operator=(const FuzzyController&) = delete;

  /// See MotionController::Drive: the task's arrival (ArrivalTurn) inside its radius, the
  /// rule base elsewhere.
  WheelCommand Drive(const Pose2& robot, const Pose2& target) const override;
  /// ControllerKind::kFuzzy.
  ControllerKind kind() const override { return ControllerKind::kFuzzy; }

  /// The rule base's evaluation with every intermediate value (no arrival rule: what the
  /// engine alone gives).
  FuzzyDetail Evaluate(const Pose2& robot, const Pose2& target) const;
  /// Evaluate() from inputs already in the rule base's frame.
  FuzzyDetail EvaluateInputs(const FuzzyInputs& in) const;
  /// Number of rules in the rule base.
  std::size_t num_rules() const { return rule_kind_.size(); }
  /// Sub-controller selected (for the left wheel) by rule i.
  SubController rule_kind(std::size_t i) const { return rule_kind_.at(i); }
  /// Each rule's share of the activation summed over every call so far, in file order.
  std::vector<RuleShare> RuleShares() const;

  /// Converts a robot/target pair to the rule base's inputs.
  static FuzzyInputs Inputs(const Pose2& robot, const Pose2& target);

 private:
  // Moves distance's Near/Far ramps to the task's arrival radius (see the constructor).
  void FollowArrival(fl::InputVariable* distance, const std::string& source);

  MotionLimits limits_;
  MotionGains gains_;
  Arrival arrival_;
  std::unique_ptr<fl::Engine> engine_;
  fl::InputVariable* distance_ = nullptr;
  fl::InputVariable* theta_r_ = nullptr;
  fl::InputVariable* theta_t_ = nullptr;
  fl::OutputVariable* left_ = nullptr;
  fl::OutputVariable* right_ = nullptr;
  std::array<fl::Constant*, 3> left_terms_{};   // by SubController
  std::array<fl::Constant*, 3> right_terms_{};  // by SubController
  std::vector<SubController> rule_kind_;
  std::vector<std::string> rule_text_;
  mutable std::vector<double> activation_total_;  // per rule, summed over calls
  mutable std::mutex mutex_;  // guards the engine's mutable evaluation state and the totals
};

}  // namespace sb::controller
