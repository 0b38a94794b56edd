#pragma once
// Ablation designs (`soccerbench ablate DESIGN.yaml`): factors of 2-4 levels crossed into
// cells (every combination, or the cells listed), each cell a paired bench of a test team
// against a reference team that is the same in every cell:
//
//   description: which part of the fuzzy controller earns goals
//   config: ../paper.yaml                  # optional base match config, relative to this file
//   matches: 200                           # per cell, the same seeds in every cell
//   duration_s: 300
//   mode: truth
//   seed: 1
//   test: {controller: fuzzy}              # the team the test-team factors change (yellow)
//   reference: {controller: proportional}  # fixed in every cell (blue)
//   factors:
//     motion: [fuzzy, proportional]        # test team: its motion law
//     arrival_cm: [1.0, 1.7]               # test team: the task's arrival radius
//     predictor: [kalman, gh]              # any key or path of the match config: the match
//
// Test-team factors: motion, arrival_cm, arrival_rule (task | controller), heading_tol_deg,
// fuzzy_backward (true | false), fuzzy_near_band_cm. Every other factor name is a key of
// the match config (`latency_ms`, `camera.noise_sigma`, `truth_noise.pos_sigma_mm`, ...):
// each level is written into the config and read by the config's own reader, so no
// factor needs code of its own and a bad path or value is refused like a bad config.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/yaml_util.h"
#include "match/options.h"

namespace sb::io {

/// What a factor changes.
enum class FactorKind {
  kMotion,         ///< the test team's motion law
  kArrivalCm,      ///< the test team's arrival radius (task rule), cm
  kArrivalRule,    ///< the test team's arrival rule (task | controller)
  kHeadingTolDeg,  ///< the test team's arrival heading tolerance, degrees
  kFuzzyBackward,  ///< fuzzy only: the rule base's backward rules kept (true) or not
  kFuzzyNearBand,  ///< fuzzy only: the Near-Far band above the arrival radius, cm
  kConfig,         ///< a key or dotted path of the match config (both teams' match)
};

/// One factor of a design.
struct AblationFactor {
  std::string name;                       ///< as written ("motion", "camera.noise_sigma")
  FactorKind kind = FactorKind::kConfig;  ///< what it changes
  std::vector<std::string> labels;  ///< each level as written, in order (the first is the base)
  std::vector<YAML::Node> values;   ///< each level's YAML value (it keeps its file position)
};

/// One cell: a level of every factor and the whole match it gives.
struct AblationCell {
  std::vector<int> levels;      ///< level index per factor (design order)
  match::MatchOptions options;  ///< test team yellow (home), reference blue (away)
};

/// A loaded design.
struct AblationDesign {
  std::string file;                     ///< source file
  std::string description;              ///< free text
  std::uint64_t content_hash = 0;       ///< FNV-1a of the file's bytes (every cell's records)
  int matches = 100;                    ///< matches per cell
  std::uint64_t seed = 1;               ///< base seed (the same seeds in every cell)
  std::string test_label;               ///< the test team as written ("fuzzy", a file)
  std::string reference_label;          ///< the reference team as written
  std::vector<AblationFactor> factors;  ///< in file order
  std::vector<AblationCell> cells;      ///< every combination, or the listed cells
  bool full_factorial = true;           ///< every combination of levels is a cell
};

/// Command-line values that win over the design's own.
struct AblationOverrides {
  std::optional<int> matches;         ///< --matches (per cell)
  std::optional<double> duration_s;   ///< --duration
  std::optional<match::Mode> mode;    ///< --mode (refused when mode is a factor)
  std::optional<std::uint64_t> seed;  ///< --seed
};

/// Loads a design and builds every cell's options. Refuses (ConfigError "file:line: key:
/// message") an unknown key, factor or level, a factor with fewer than 2 or more than 4
/// levels, repeated levels or cells, and levels that do not apply to a cell's motion law.
AblationDesign LoadAblationDesign(const std::string& path, const AblationOverrides& o = {});

/// "motion=fuzzy arrival_cm=1.7": a cell's levels.
std::string CellLabel(const AblationDesign& d, const AblationCell& c);

}  // namespace sb::io

/// Names of the test-team factors; any other name is a config path (kConfig has no name).
template <>
struct sb::ChoiceTable<sb::io::FactorKind> {
  static constexpr std::array<std::pair<io::FactorKind, const char*>, 6> kNames{
      {{io::FactorKind::kMotion, "motion"},
       {io::FactorKind::kArrivalCm, "arrival_cm"},
       {io::FactorKind::kArrivalRule, "arrival_rule"},
       {io::FactorKind::kHeadingTolDeg, "heading_tol_deg"},
       {io::FactorKind::kFuzzyBackward, "fuzzy_backward"},
       {io::FactorKind::kFuzzyNearBand, "fuzzy_near_band_cm"}}};
};
