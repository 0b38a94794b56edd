#include "controller/fuzzy.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <fl/Headers.h>

#include "common/angle.h"

namespace sb::controller {

namespace {

constexpr std::array<const char*, 3> kTermNames = {"forward", "backward", "turn"};

[[noreturn]] void Fail(const std::string& source, const std::string& why) {
  throw std::invalid_argument("fuzzy rule base " + source + ": " + why);
}

fl::InputVariable* RequireInput(fl::Engine* e, const std::string& src, const char* name) {
  if (!e->hasInputVariable(name)) Fail(src, std::string("missing input variable '") + name + "'");
  return e->getInputVariable(name);
}

fl::OutputVariable* RequireOutput(fl::Engine* e, const std::string& src, const char* name) {
  if (!e->hasOutputVariable(name)) {
    Fail(src, std::string("missing output variable '") + name + "'");
  }
  return e->getOutputVariable(name);
}

void FindTerms(fl::OutputVariable* v, const std::string& src, std::array<fl::Constant*, 3>* out) {
  for (std::size_t k = 0; k < kTermNames.size(); ++k) {
    if (!v->hasTerm(kTermNames[k])) {
      Fail(src, "output '" + v->getName() + "' lacks term '" + kTermNames[k] + "'");
    }
    auto* c = dynamic_cast<fl::Constant*>(v->getTerm(kTermNames[k]));
    if (c == nullptr) {
      Fail(src, "output '" + v->getName() + "' term '" + kTermNames[k] +
                    "' must be a Constant (its value is set per call)");
    }
    (*out)[k] = c;
  }
}

}  // namespace

FuzzyController::FuzzyController(const MotionLimits& limits, const MotionGains& gains,
                                 const std::string& text, const std::string& source_name,
                                 bool is_fis, const Arrival& arrival)
    : limits_(limits), gains_(gains), arrival_(arrival) {
  limits_.Validate();
  gains_.Validate();
  arrival_.Validate();
  try {
    if (is_fis) {
      engine_.reset(fl::FisImporter().fromString(text));
    } else {
      engine_.reset(fl::FllImporter().fromString(text));
    }
  } catch (const fl::Exception& e) {
    Fail(source_name, e.getWhat());
  }
  if (!engine_) Fail(source_name, "the importer returned no engine");
  distance_ = RequireInput(engine_.get(), source_name, "distance");
  theta_r_ = RequireInput(engine_.get(), source_name, "theta_r");
  theta_t_ = RequireInput(engine_.get(), source_name, "theta_t");
  left_ = RequireOutput(engine_.get(), source_name, "left");
  right_ = RequireOutput(engine_.get(), source_name, "right");
  if (arrival_.rule == ArrivalRule::kTask) FollowArrival(distance_, source_name);
  FindTerms(left_, source_name, &left_terms_);
  FindTerms(right_, source_name, &right_terms_);
  std::string status;
  if (!engine_->isReady(&status)) Fail(source_name, "engine not ready: " + status);
  if (engine_->numberOfRuleBlocks() == 0) Fail(source_name, "no rule block");
  // Map each rule to the sub-controller it selects for the left wheel (for weights/tests).
  for (fl::RuleBlock* block : engine_->ruleBlocks()) {
    for (fl::Rule* rule : block->rules()) {
      if (!rule->isLoaded()) Fail(source_name, "rule not loaded: " + rule->getText());
      SubController kind = SubController::kForward;
      bool found = false;
      for (fl::Proposition* p : rule->getConsequent()->conclusions()) {
        if (p->variable != left_) continue;
        for (std::size_t k = 0; k < 3; ++k) {
          if (p->term == left_terms_[k]) {
            kind = static_cast<SubController>(k);
            found = true;
          }
        }
      }
      if (!found) Fail(source_name, "rule does not set 'left': " + rule->getText());
      rule_kind_.push_back(kind);
      rule_text_.push_back(rule->getText());
    }
  }
  activation_total_.assign(rule_kind_.size(), 0.0);
  // Default when no rule fires (exactly at the posture): stand still.
  left_->setDefaultValue(0.0);
  right_->setDefaultValue(0.0);
}

FuzzyController::~FuzzyController() = default;

void FuzzyController::FollowArrival(fl::InputVariable* distance, const std::string& source) {
  auto* near =
      distance->hasTerm("Near") ? dynamic_cast<fl::Ramp*>(distance->getTerm("Near")) : nullptr;
  auto* far =
      distance->hasTerm("Far") ? dynamic_cast<fl::Ramp*>(distance->getTerm("Far")) : nullptr;
  if (!near || !far) {
    Fail(source,
         "the task's arrival moves distance's Near and Far, which must be Ramp terms "
         "(or use the arrival rule 'controller')");
  }
  const double r = arrival_.radius_cm;
  // No band: the ramp sits just inside the radius, where ArrivalTurn decides, so the
  // translation rules act alone from the radius out.
  const double lo = gains_.near_band_cm > 0.0 ? r : r - 0.01;
  const double hi = gains_.near_band_cm > 0.0 ? r + gains_.near_band_cm : r;
  near->setStart(hi);
  near->setEnd(lo);
  far->setStart(lo);
  far->setEnd(hi);
}

FuzzyInputs FuzzyController::Inputs(const Pose2& robot, const Pose2& target) {
  // SI -> paper units: cm and degrees. theta_r from the desired heading (rule 1's frame),
  // theta_t = the target's bearing seen from the robot (eq. 9's wrapped theta_T - theta_R).
  const double dx_cm = 100.0 * (target.x - robot.x);
  const double dy_cm = 100.0 * (target.y - robot.y);
  FuzzyInputs in;
  in.distance_cm = std::hypot(dx_cm, dy_cm);
  const double heading_deg = RadToDeg(robot.theta);
  const double desired_deg = RadToDeg(target.theta);  // the desired heading theta_d
  // At the target the bearing is undefined; use the heading (theta_t = 0).
  const double bearing_deg =
      in.distance_cm > 1e-9 ? RadToDeg(std::atan2(dy_cm, dx_cm)) : heading_deg;
  in.theta_r_deg = WrapDegrees(heading_deg - desired_deg);
  in.theta_t_deg = WrapDegrees(bearing_deg - heading_deg);
  return in;
}

FuzzyDetail FuzzyController::EvaluateInputs(const FuzzyInputs& in) const {
  FuzzyDetail out;
  out.inputs = in;
  const double max_cmps = 100.0 * limits_.max_wheel_speed_mps;
  // theta_t is already relative to the heading, so theta_r = 0 in eqs. (9) and (13).
  out.sub[0] = ForwardControl(in.distance_cm, in.theta_t_deg, 0.0, gains_, max_cmps);
  out.sub[1] = BackwardControl(in.distance_cm, in.theta_t_deg, 0.0, gains_, max_cmps);
  // Rule 1's TurnControl(theta_R, 0): the desired heading is 0 in this frame.
  out.sub[2] = TurnControl(0.0, in.theta_r_deg, gains_, max_cmps);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t k = 0; k < 3; ++k) {
      left_terms_[k]->setValue(out.sub[k].left);
      right_terms_[k]->setValue(out.sub[k].right);
    }
    distance_->setValue(in.distance_cm);
    theta_r_->setValue(in.theta_r_deg);
    theta_t_->setValue(in.theta_t_deg);
    engine_->process();
    out.blended.left = left_->getValue();
    out.blended.right = right_->getValue();
    out.rule_activation.reserve(rule_kind_.size());
    std::size_t i = 0;
    for (const fl::RuleBlock* block : engine_->ruleBlocks()) {
      for (const fl::Rule* rule : block->rules()) {
        const double a = rule->getActivationDegree();
        out.rule_activation.push_back(a);
        activation_total_[i] += a;
        out.weight[static_cast<std::size_t>(rule_kind_[i++])] += a;
      }
    }
  }
  if (!std::isfinite(out.blended.left) || !std::isfinite(out.blended.right)) out.blended = {};
  out.blended = SaturateKeepRatio(out.blended, max_cmps);
  out.command = {0.01 * out.blended.left, 0.01 * out.blended.right};  // cm/s -> m/s
  return out;
}

std::vector<RuleShare> FuzzyController::RuleShares() const {
  std::lock_guard<std::mutex> lock(mutex_);
  double total = 0.0;
  for (double a : activation_total_) total += a;
  std::vector<RuleShare> out;
  for (std::size_t i = 0; i < rule_text_.size(); ++i) {
    out.push_back({rule_text_[i], total > 0 ? activation_total_[i] / total : 0.0});
  }
  return out;
}

FuzzyDetail FuzzyController::Evaluate(const Pose2& robot, const Pose2& target) const {
  RequireFinitePose(robot, "robot");
  RequireFinitePose(target, "target");
  return EvaluateInputs(Inputs(robot, target));
}

WheelCommand FuzzyController::Drive(const Pose2& robot, const Pose2& target) const {
  RequireFinitePose(robot, "robot");
  RequireFinitePose(target, "target");
  const FuzzyInputs in = Inputs(robot, target);
  // The task's arrival, in the rule base's frame (desired heading 0, heading theta_r).
  if (const auto turn = ArrivalTurn(arrival_, in.distance_cm, 0.0, in.theta_r_deg, gains_,
                                    100.0 * limits_.max_wheel_speed_mps)) {
    return {0.01 * turn->left, 0.01 * turn->right};
  }
  return EvaluateInputs(in).command;
}

}  // namespace sb::controller
