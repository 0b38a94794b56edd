#include "controller/fuzzy_shape.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include <fl/Headers.h>

namespace sb::controller {
namespace {

template <typename T>
T* Term(fl::InputVariable* v, const char* name) {
  if (!v->hasTerm(name)) {
    throw std::invalid_argument("ReshapeRuleBase: " + v->getName() + " has no term " + name);
  }
  T* t = dynamic_cast<T*>(v->getTerm(name));
  if (!t) throw std::invalid_argument("ReshapeRuleBase: " + v->getName() + "." + name + " type");
  return t;
}

void Partition(fl::InputVariable* v, double side) {
  Term<fl::Triangle>(v, "N180")->configure(fl::Op::str(-360.0 + side) + " -180 " +
                                           fl::Op::str(-side));
  Term<fl::Triangle>(v, "N90")->configure("-180 " + fl::Op::str(-side) + " 0");
  Term<fl::Triangle>(v, "Z")->configure(fl::Op::str(-side) + " 0 " + fl::Op::str(side));
  Term<fl::Triangle>(v, "P90")->configure("0 " + fl::Op::str(side) + " 180");
  Term<fl::Triangle>(v, "P180")->configure(fl::Op::str(side) + " 180 " + fl::Op::str(360.0 - side));
}

// Parses FuzzyLite Language text; a parse error is std::invalid_argument "<who>: ...".
std::unique_ptr<fl::Engine> ParseFll(const std::string& fll, const char* who) {
  try {
    return std::unique_ptr<fl::Engine>(fl::FllImporter().fromString(fll));
  } catch (const fl::Exception& ex) {
    throw std::invalid_argument(std::string(who) + ": " + ex.what());
  }
}

}  // namespace

void FuzzyShape::Validate() const {
  if (!(near_full_cm >= 0.0 && far_full_cm > near_full_cm && std::isfinite(far_full_cm))) {
    throw std::invalid_argument("FuzzyShape: need 0 <= near_full_cm < far_full_cm");
  }
  for (const double s : {theta_r_side_deg, theta_t_side_deg}) {
    if (!(s > 0.0 && s < 180.0))
      throw std::invalid_argument("FuzzyShape: side must be in (0, 180)");
  }
}

std::string ReshapeRuleBase(const std::string& fll, const FuzzyShape& shape) {
  shape.Validate();
  const std::unique_ptr<fl::Engine> e = ParseFll(fll, "ReshapeRuleBase");
  for (const char* name : {"distance", "theta_r", "theta_t"}) {
    if (!e->hasInputVariable(name)) {
      throw std::invalid_argument(std::string("ReshapeRuleBase: no input variable ") + name);
    }
  }
  fl::InputVariable* d = e->getInputVariable("distance");
  const std::string lo = fl::Op::str(shape.near_full_cm), hi = fl::Op::str(shape.far_full_cm);
  Term<fl::Ramp>(d, "Near")->configure(hi + " " + lo);
  Term<fl::Ramp>(d, "Far")->configure(lo + " " + hi);
  Partition(e->getInputVariable("theta_r"), shape.theta_r_side_deg);
  Partition(e->getInputVariable("theta_t"), shape.theta_t_side_deg);
  return fl::FllExporter().toString(e.get());
}

std::string WithoutBackwardRules(const std::string& fll) {
  const std::unique_ptr<fl::Engine> e = ParseFll(fll, "WithoutBackwardRules");
  int changed = 0;
  for (fl::RuleBlock* block : e->ruleBlocks()) {
    for (fl::Rule* rule : block->rules()) {
      std::string text = rule->getText();
      const std::string from = " is backward", to = " is forward";
      bool any = false;
      for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
        text.replace(at, from.size(), to);
        any = true;
      }
      if (any) {
        rule->setText(text);
        ++changed;
      }
    }
  }
  if (changed == 0) throw std::invalid_argument("WithoutBackwardRules: no rule selects backward");
  return fl::FllExporter().toString(e.get());
}

}  // namespace sb::controller
