#pragma once
// Scenario and match-config files: a start placement, match options and
// expectations, read strictly from YAML (unknown keys and bad values name
// file:line:key).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/yaml_util.h"
#include "match/options.h"
#include "match/scenario.h"

namespace sb::io {

using match::MatchOptions;
using match::Scenario;

/// Reads the match-options keys of a scenario / config mapping into *o.
void ReadMatchOptions(StrictMap& m, MatchOptions* o);

/// Loads a scenario file, or an installed scenario by name ("kickoff": sb::ScenarioPath);
/// throws ConfigError "file:line: key: message".
Scenario LoadScenario(const std::string& path);

/// Parses scenario text (`name` stands for the file in messages).
Scenario ParseScenario(const std::string& text, const std::string& name);

/// A match config file (the scenario schema without expectations).
struct MatchConfigFile {
  MatchOptions options;               ///< the options it sets over the defaults
  std::optional<std::uint64_t> seed;  ///< its `seed:`, when it has one
  std::uint64_t content_hash = 0;     ///< FNV-1a of the file's bytes (in bench records)
};

/// Loads a match config file over `base` (the command's defaults: the file sets what it
/// names, the rest keeps base's value); throws ConfigError "file:line: key: message".
MatchConfigFile LoadMatchConfigFile(const std::string& path,
                                    const MatchOptions& base = MatchOptions{});

/// Reads a match config already parsed (`name` stands for the file in messages) over
/// `base`, as LoadMatchConfigFile does; throws ConfigError "name:line: key: message".
MatchOptions ParseMatchConfigNode(const YAML::Node& root, const std::string& name,
                                  const MatchOptions& base);

/// "yellow0" .. "blue2" -> RobotId; throws std::invalid_argument.
RobotId ParseRobotName(const std::string& s);
/// RobotId -> "yellow0" .. "blue2".
std::string RobotName(RobotId r);

}  // namespace sb::io
