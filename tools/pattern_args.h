#pragma once
// The pattern options shared by `match`, `bench`, `render` and `detect`:
// --pattern (both teams), --yellow-pattern, --blue-pattern (config/patterns/*.yaml).

#include <CLI/CLI.hpp>

#include <array>
#include <string>
#include <vector>

#include "common/pattern.h"

namespace sb::tools {

/// The parsed options.
struct PatternArgs {
  std::string both, yellow, blue;
};

/// The files these options read (an output must be none of them).
inline std::vector<std::string> PatternInputs(const PatternArgs& a) {
  return {a.both, a.yellow, a.blue};
}

/// Adds the three options to `app`.
void AddPatternOptions(CLI::App* app, PatternArgs* args);

/// The patterns (index TeamColor) after applying the options over `base`. Throws
/// std::invalid_argument when --pattern is given with a team's own option, and
/// io::ConfigError naming the file for a bad pattern file.
std::array<RobotPattern, 2> ApplyPatternOptions(const PatternArgs& args,
                                                std::array<RobotPattern, 2> base);

}  // namespace sb::tools
