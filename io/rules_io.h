#pragma once
// Fuzzy rule-base files: FuzzyLite Language (.fll) or MATLAB (.fis, by extension).

#include <string>

#include "controller/motion.h"

namespace sb::io {

/// Reads a rule-base file; throws ConfigError "path: cannot open file". Its content is
/// checked when a controller is built from it (std::invalid_argument naming the file).
controller::RuleBase LoadRuleBase(const std::string& path);

}  // namespace sb::io
