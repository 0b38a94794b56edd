#pragma once
// `soccerbench ablate`: every cell of a factorial design (io/ablation_io.h) as a paired
// bench of the test team against the fixed reference, with the same seeds and side swaps
// in every cell (common random numbers), so a factor's effect is estimated from paired
// per-seed differences between cells. Cells run one after another on `jobs` threads,
// each into its own resumable JSONL file under --out DIR.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench.h"
#include "bench/posture.h"
#include "io/ablation_io.h"

namespace sb::bench {

/// An ablation run (or one shard of it).
struct AblateOptions {
  io::AblationDesign design;      ///< factors, cells and their options
  int jobs = 1;                   ///< worker threads
  int shard_index = 0;            ///< this shard of every cell (whole side-swapped pairs)
  int shard_count = 1;            ///< number of shards
  std::string out_dir;            ///< "" = no files; else DIR/cell-KK[.shard-IofN].jsonl
  bool resume = false;            ///< continue the files in out_dir
  bool check_invariants = false;  ///< check the simulator's invariants every frame
  /// resume, and GroupAblationRecords: take records of other builds (--allow-mixed-builds)
  bool allow_mixed_builds = false;
};

/// The bench of cell `k` (its records name the design's hash as their config_hash).
BenchOptions CellBench(const AblateOptions& a, std::size_t k);

/// The JSONL file of cell `k` in a.out_dir.
std::string CellFile(const AblateOptions& a, std::size_t k);

/// Called after each match with (matches done, matches in all).
using AblateProgress = std::function<void(int, int)>;

/// Plays the shard of every cell; returns each cell's results in index order. With
/// out_dir, writes (or, with resume, continues) each cell's file and a manifest that
/// ties the folder to the design: another design's folder is refused. `builds` (if given)
/// gets the distinct builds of the cells' records when a.allow_mixed_builds kept records
/// of other builds (bench::MixedBuilds), else stays empty.
std::vector<std::vector<match::MatchResult>> RunAblation(const AblateOptions& a,
                                                         const AblateProgress& progress = {},
                                                         std::vector<io::json>* builds = nullptr);

/// Records of one design's cells read from files, grouped by cell (each record is
/// matched to the cell whose run identity it carries); throws io::ConfigError for a
/// record of no cell of the design, repeated indices, or (unless a.allow_mixed_builds)
/// records of more than one build (CheckBuilds). `missing` gets each cell's absent indices.
std::vector<std::vector<match::MatchResult>> GroupAblationRecords(
    const AblateOptions& a, const std::vector<SourcedRecord>& records,
    std::vector<std::vector<std::int64_t>>* missing);

/// Per cell and unit (match index or drill trial) values of one measure: cells[c][u].
/// `units` names the units (the same in every cell; cells lacking one are dropped from
/// the comparison).
struct CellValues {
  std::vector<std::int64_t> units;          ///< unit ids, ascending
  std::vector<std::vector<double>> values;  ///< [cell][unit], same order as units
};

/// The main effect of each level of each factor against its first level, and (full
/// factorial) the two-factor interactions, each as a mean over units of paired contrasts
/// between cells that differ in the factor(s) only, with a 95 % t-interval ("ci95": null
/// and "ci_note": "n too small" below kMinIntervalN units).
nlohmann::ordered_json EffectsJson(const io::AblationDesign& d, const CellValues& v);

/// The goal-rate report: design, cells (goals for and against with CountRate intervals,
/// the paired difference with a t-interval; none below kMinIntervalN matches), effects and
/// interactions on the goal difference.
nlohmann::ordered_json AblationReport(const io::AblationDesign& d,
                                      const std::vector<std::vector<match::MatchResult>>& cells);

/// A human table of an ablation or drill report.
std::string HumanAblation(const nlohmann::ordered_json& report);

/// Which drill the design's cells run instead of matches.
enum class AblateDrill { kPosture, kShoot };

/// Runs the drill of every cell (the test team's law and settings, the cell's match
/// options) on the same trials, and reports per cell the p50 time to posture and the
/// success rate (shoot: the goal rate), and the effects on each.
nlohmann::ordered_json RunAblationDrill(const io::AblationDesign& d, AblateDrill drill, int trials,
                                        int jobs, Plant plant, const AblateProgress& progress = {});

}  // namespace sb::bench

/// Names of the ablation drills ("posture", "shoot").
template <>
struct sb::ChoiceTable<sb::bench::AblateDrill> {
  static constexpr std::array<std::pair<bench::AblateDrill, const char*>, 2> kNames{
      {{bench::AblateDrill::kPosture, "posture"}, {bench::AblateDrill::kShoot, "shoot"}}};
};
