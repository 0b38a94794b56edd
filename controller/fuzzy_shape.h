#pragma once
// The tunable shape of a fuzzy rule base: the Near/Far band of `distance` and the
// breakpoints of the theta_r and theta_t partitions. The rules stay as they are;
// only the membership functions move.

#include <string>

namespace sb::controller {

/// Membership breakpoints (the paper's units: cm, degrees).
struct FuzzyShape {
  double near_full_cm = 1.70;      ///< Near = 1 at and below this distance (the shipped step)
  double far_full_cm = 1.75;       ///< Far = 1 at and above this distance
  double theta_r_side_deg = 90.0;  ///< theta_r's N90 / P90 peaks (N180..P180 keep summing to 1)
  double theta_t_side_deg = 90.0;  ///< theta_t's N90 / P90 peaks
  /// Throws std::invalid_argument naming the field unless 0 <= near < far and 0 < side < 180.
  void Validate() const;
};

/// The FuzzyLite Language text of `fll` with its distance, theta_r and theta_t terms
/// reshaped (five triangles -180, -side, 0, side, 180 for each angle). Throws
/// std::invalid_argument when the text lacks those variables or terms.
std::string ReshapeRuleBase(const std::string& fll, const FuzzyShape& shape);

/// The FuzzyLite Language text of `fll` with every rule that selects the backward
/// sub-controller selecting the forward one instead (the ablation "no backward rules").
/// Throws std::invalid_argument when the text does not parse or has no such rule (the
/// ablation would change nothing).
std::string WithoutBackwardRules(const std::string& fll);

}  // namespace sb::controller
