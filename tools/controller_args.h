#pragma once
// The controller options shared by `match`, `bench` and `tune`: --home-config and
// --away-config (a controller file: kind, gains, rule base) and --fll (a rule base
// for every fuzzy side that has none from its file).

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "match/options.h"

namespace sb::tools {

/// The parsed options.
struct ControllerArgs {
  std::string home_config, away_config, fll;
  CLI::Option* home_config_opt = nullptr;
  CLI::Option* away_config_opt = nullptr;
};

/// The files these options read (an output must be none of them).
inline std::vector<std::string> ControllerInputs(const ControllerArgs& a) {
  return {a.home_config, a.away_config, a.fll};
}

/// Adds the three options to `app`.
void AddControllerOptions(CLI::App* app, ControllerArgs* args);

/// Applies them to `opt` (home = yellow, away = blue). `home_given` / `away_given`: an
/// explicit --home / --away, which must not contradict a config file. Throws
/// std::invalid_argument or io::ConfigError naming the option or file.
void ApplyControllerOptions(const ControllerArgs& args, bool home_given, bool away_given,
                            match::MatchOptions* opt);

}  // namespace sb::tools
