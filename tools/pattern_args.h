#pragma once
// The pattern options shared by `match`, `bench`, `render` and `detect`:
// --pattern (both teams), --yellow-pattern, --blue-pattern (config/patterns/*.yaml).

#include <CLI/CLI.hpp>

#include <array>
#include <string>
#include <vector>

#include "common/pattern.h"

namespace sb::tools {

/// Throws io::ConfigError (exit 2) for a pattern refused by the run it is used in;
/// defined in the .cc, which keeps io/ out of this header.
[[noreturn]] void ThrowPatternError(const std::string& message);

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

/// Runs `build` (which checks the patterns against the camera, vision and physics);
/// a refusal naming "patterns.yellow" / "patterns.blue" is rethrown as a ConfigError
/// that starts with the option and file the pattern came from.
template <typename F>
auto WithPatternFiles(const PatternArgs& a, F build) -> decltype(build()) {
  try {
    return build();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const bool yellow = what.find("patterns.yellow") != std::string::npos;
    const bool blue = what.find("patterns.blue") != std::string::npos;
    std::string from;
    if ((yellow || blue) && !a.both.empty()) from = "--pattern " + a.both;
    if (yellow && !a.yellow.empty()) from = "--yellow-pattern " + a.yellow;
    if (blue && !a.blue.empty()) from = "--blue-pattern " + a.blue;
    if (from.empty()) throw;
    ThrowPatternError(from + ": " + what);
  }
}

}  // namespace sb::tools
