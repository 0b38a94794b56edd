// `soccerbench ablate DESIGN.yaml`: a factorial experiment over the test team's motion law,
// arrival, fuzzy parts and any match-config field (bench/ablate.h), and the ablation side
// of `soccerbench merge --design`.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "bench/ablate.h"
#include "bench/progress.h"
#include "bench/summary.h"
#include "io/files.h"
#include "io/record.h"
#include "report/forest_plot.h"
#include "tools/commands.h"

namespace sb::tools {
namespace {

struct AblateArgs {
  std::string design, out, shard, plot;
  int matches = 0, jobs = 1, trials = 100;
  double duration_s = 300.0;
  match::Mode mode = match::Mode::kTruth;
  std::uint64_t seed = 1;
  bool json = false, resume = false, check_invariants = false, allow_mixed_builds = false;
  bench::AblateDrill drill = bench::AblateDrill::kPosture;
  bench::Plant plant = bench::Plant::kDynamic;
};

void Refuse(bool bad, const std::string& what) {
  if (bad) throw std::invalid_argument(what);
}

std::string LevelText(const nlohmann::ordered_json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

// The report's effects (and interactions) on `key` as forest-plot rows.
std::vector<report::ForestRow> Rows(const nlohmann::ordered_json& r, const std::string& effects,
                                    const std::string& interactions) {
  std::vector<report::ForestRow> rows;
  // An estimate without an interval (n too small) is a point without a bar.
  const auto row = [](std::string label, const nlohmann::ordered_json& e) {
    const double m = e["mean"].get<double>();
    const bool ci = !e["ci95"].is_null();
    return report::ForestRow{std::move(label), m, ci ? e["ci95"][0].get<double>() : m,
                             ci ? e["ci95"][1].get<double>() : m, ci};
  };
  for (const auto& e : r[effects]) {
    if (e["mean"].is_null()) continue;
    rows.push_back(row(
        e["factor"].get<std::string>() + " " + LevelText(e["level"]) + " vs " + LevelText(e["vs"]),
        e));
  }
  if (r.contains(interactions) && r[interactions].is_array()) {
    for (const auto& e : r[interactions]) {
      rows.push_back(row(e["factors"][0].get<std::string>() + " x " +
                             e["factors"][1].get<std::string>() + " (" + LevelText(e["levels"][0]) +
                             ", " + LevelText(e["levels"][1]) + ")",
                         e));
    }
  }
  return rows;
}

void WritePlot(const std::string& path, const nlohmann::ordered_json& r) {
  if (path.empty()) return;
  const std::string title = "ablation " + r["design"]["file"].get<std::string>();
  if (!r.contains("drill")) {
    io::WriteImage(path, report::DrawForestPlot(Rows(r, "effects", "interactions"),
                                                "effect on goals per match, test - reference "
                                                "(95% paired CI)",
                                                title));
  } else if (r["drill"] == "posture") {
    io::WriteImage(
        path, report::DrawForestPlot(Rows(r, "effects_time_s", "interactions_time_s"),
                                     "effect on the time to posture, s (95% paired CI)", title));
  } else {
    io::WriteImage(path, report::DrawForestPlot(Rows(r, "effects_success", "interactions_success"),
                                                "effect on the goal rate (95% paired CI)", title));
  }
}

// Marks a report made of records of several builds (--allow-mixed-builds).
void MarkBuilds(const std::vector<io::json>& builds, nlohmann::ordered_json* r) {
  if (builds.empty()) return;
  (*r)["mixed_builds"] = true;
  (*r)["builds"] = builds;
}

void Print(const nlohmann::ordered_json& r, bool json) {
  if (json) {
    std::cout << r.dump(2) << "\n";
  } else {
    std::cout << bench::HumanAblation(r);
  }
}

}  // namespace
}  // namespace sb::tools

namespace sb::tools {

int MergeAblation(const std::string& design, const std::vector<std::string>& paths, bool json,
                  const std::string& plot, bool partial, bool mixed_builds) {
  namespace fs = std::filesystem;
  io::CheckOutputPath("--plot", plot, {design}, /*image=*/true);
  bench::AblateOptions a;
  a.design = io::LoadAblationDesign(design);
  a.allow_mixed_builds = mixed_builds;
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    if (fs::is_directory(p)) {
      std::vector<std::string> inside;
      for (const auto& e : fs::directory_iterator(p)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("cell-", 0) == 0 && e.path().extension() == ".jsonl") {
          inside.push_back(e.path().string());
        }
      }
      if (inside.empty()) throw io::ConfigError(p + ": no cell-*.jsonl files in it");
      std::sort(inside.begin(), inside.end());
      files.insert(files.end(), inside.begin(), inside.end());
    } else {
      files.push_back(p);
    }
  }
  std::vector<bench::SourcedRecord> all;
  for (const auto& f : files) bench::AddSourcedRecords(io::ReadJsonl(f), f, &all);
  std::vector<std::vector<std::int64_t>> missing;
  const auto cells = bench::GroupAblationRecords(a, all, &missing);
  nlohmann::ordered_json r = bench::AblationReport(a.design, cells);
  std::size_t absent = 0;
  for (std::size_t k = 0; k < missing.size(); ++k) {
    r["cells"][k]["missing"] = missing[k].size();
    absent += missing[k].size();
  }
  if (absent > 0) {
    std::fprintf(stderr, "merge: %zu matches of the design are missing%s\n", absent,
                 partial ? " (see each cell's \"missing\"); effects use the matches every "
                           "cell has"
                         : "; --partial reports the rest");
    // A report of part of a design is not the design's: only on request, and marked.
    if (!partial) return 1;
  }
  r["partial"] = absent > 0;
  r["missing"] = absent;
  MarkBuilds(bench::MixedBuilds(all), &r);
  WritePlot(plot, r);
  Print(r, json);
  return 0;
}

void AddAblateCommand(CLI::App& app, Handler* run) {
  auto a = std::make_shared<AblateArgs>();
  CLI::App* c = app.add_subcommand(
      "ablate", "Factorial experiment: which factor changes the goal rate (paired CIs)");
  c->add_option("design", a->design, "design YAML (config/ablations/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  auto* o_matches =
      c->add_option("--matches", a->matches, "matches per cell (default: the design's matches:)")
          ->check(Within(2, 1000000));
  c->add_option("--jobs", a->jobs, "worker threads (default 1)")->check(Within(1, 256));
  auto* o_dur = c->add_option("--duration", a->duration_s,
                              "seconds per match (default: the design's, else 300)")
                    ->check(Within(0.001, 86400.0));
  auto* o_mode = AddChoiceOption(c, "--mode", &a->mode, "observation source over the design's");
  auto* o_seed = c->add_option("--seed", a->seed, "base seed (default: the design's seed:)")
                     ->check(SeedCheck());
  c->add_flag("--json", a->json, "print the report as JSON");
  auto* o_out =
      c->add_option("--out", a->out, "folder of one resumable JSONL file per cell (cell-KK.jsonl)");
  auto* o_resume = c->add_flag("--resume", a->resume, "continue the cells in --out");
  auto* o_mixed = c->add_flag("--allow-mixed-builds", a->allow_mixed_builds,
                              "with --resume: keep the cells' records of another build (the "
                              "report lists the builds)");
  auto* o_shard = c->add_option("--shard", a->shard,
                                "run shard i/N of every cell (merge --design combines them)");
  c->add_option("--plot", a->plot, "PNG forest plot of the effects");
  auto* o_inv = c->add_flag("--check-invariants", a->check_invariants,
                            "check the simulator's invariants every frame");
  auto* o_drill = AddChoiceOption(c, "--drill", &a->drill, "the design's cells as a drill");
  auto* o_trials = c->add_option("--trials", a->trials, "drill trials per cell (default 100)")
                       ->check(Within(1, 1000000));
  auto* o_plant = AddChoiceOption(c, "--plant", &a->plant, "posture drill: where the robot moves");
  c->callback([=] {
    *run = [=]() -> int {
      const bool drill = o_drill->count() > 0;
      Refuse(drill && (o_out->count() || o_resume->count() || o_shard->count() || o_inv->count() ||
                       o_matches->count()),
             "--out, --resume, --shard, --check-invariants and --matches apply to matches, not "
             "--drill (use --trials)");
      Refuse(!drill && o_trials->count(), "--trials applies to --drill only");
      Refuse(o_plant->count() && !(drill && a->drill == bench::AblateDrill::kPosture),
             "--plant applies to --drill posture only");
      Refuse(o_resume->count() && !o_out->count(), "--resume needs --out DIR");
      Refuse(o_mixed->count() && !o_resume->count(),
             "--allow-mixed-builds applies to --resume only");
      io::AblationOverrides over;
      if (o_matches->count()) over.matches = a->matches;
      if (o_dur->count()) over.duration_s = a->duration_s;
      if (o_mode->count()) over.mode = a->mode;
      if (o_seed->count()) over.seed = a->seed;
      bench::AblateOptions opt;
      opt.design = io::LoadAblationDesign(a->design, over);
      opt.jobs = a->jobs;
      opt.out_dir = a->out;
      opt.resume = a->resume;
      opt.check_invariants = a->check_invariants;
      opt.allow_mixed_builds = a->allow_mixed_builds;
      if (!a->shard.empty()) {
        std::tie(opt.shard_index, opt.shard_count) = bench::ParseShard(a->shard);
      }
      io::CheckOutputPath("--plot", a->plot, {a->design}, /*image=*/true);
      if (drill) {
        bench::ProgressLine line(static_cast<int>(opt.design.cells.size()), "cells");
        const auto r = bench::RunAblationDrill(opt.design, a->drill, a->trials, a->jobs, a->plant,
                                               [&](int, int) { line.Tick(); });
        line.Finish();
        WritePlot(a->plot, r);
        Print(r, a->json);
        return 0;
      }
      const int per_cell = static_cast<int>(
          bench::ShardIndices(opt.design.matches, opt.shard_index, opt.shard_count).size());
      bench::ProgressLine line(per_cell * static_cast<int>(opt.design.cells.size()), "matches");
      int shown = 0;
      std::vector<io::json> builds;
      const auto cells = bench::RunAblation(
          opt,
          [&](int done, int) {
            while (shown < done) {
              line.Tick();
              ++shown;
            }
          },
          &builds);
      line.Finish();
      nlohmann::ordered_json r = bench::AblationReport(opt.design, cells);
      MarkBuilds(builds, &r);
      WritePlot(a->plot, r);
      Print(r, a->json);
      return 0;
    };
  });
}

}  // namespace sb::tools
