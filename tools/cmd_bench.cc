// `soccerbench bench` (goal-rate benchmark, drill, sweep) and `soccerbench
// merge` (shards -> the same summary).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "bench/bench.h"
#include "bench/drill.h"
#include "bench/posture.h"
#include "bench/progress.h"
#include "bench/summary.h"
#include "bench/sweep.h"
#include "io/camera_io.h"
#include "io/files.h"
#include "io/record.h"
#include "io/scenario_io.h"
#include "match/match.h"
#include "report/ecdf_plot.h"
#include "report/interval_plot.h"
#include "tools/commands.h"
#include "tools/controller_args.h"
#include "tools/pattern_args.h"

namespace sb::tools {
namespace {

enum class DrillKind { kShoot, kPosture };

struct BenchArgs {
  match::MatchOptions cli;  // values given on the command line
  int matches = 10, jobs = 1;
  std::uint64_t seed = 1;
  std::string out, shard, sweep, plot, vision_plot, config, rss_log, camera;
  DrillKind drill = DrillKind::kShoot;
  bool json = false, resume = false, check_invariants = false, strict = false;
  bool allow_mixed_builds = false;
  bench::Plant plant = bench::Plant::kDynamic;
  int trials = 50;
  double time_limit_s = 8.0;
};

struct MergeArgs {
  std::vector<std::string> files;
  std::string design, plot;
  bool json = false, partial = false, allow_mixed_builds = false;
};

void PrintSummary(const bench::BenchSummary& s, bool json) {
  if (json) {
    std::cout << bench::ToJson(s).dump(2) << "\n";
  } else {
    std::cout << bench::HumanSummary(s);
  }
}

bench::BenchSummary SummaryOf(std::vector<match::MatchResult> results,
                              std::vector<std::int64_t> missing) {
  bench::BenchSummary s = bench::Summarize(std::move(results));
  s.missing = std::move(missing);
  return s;
}

// An option that does not apply to what was asked is an error, not ignored.
void Refuse(bool bad, const std::string& what) {
  if (bad) throw std::invalid_argument(what);
}

}  // namespace
}  // namespace sb::tools

template <>
struct sb::ChoiceTable<sb::tools::DrillKind> {
  static constexpr std::array<std::pair<tools::DrillKind, const char*>, 2> kNames{
      {{tools::DrillKind::kShoot, "shoot"}, {tools::DrillKind::kPosture, "posture"}}};
};

namespace sb::tools {

void AddBenchCommands(CLI::App& app, Handler* run) {
  auto a = std::make_shared<BenchArgs>();
  a->cli.mode = match::Mode::kTruth;  // the bench defaults to truth mode (speed)
  CLI::App* c = app.add_subcommand("bench", "Goal-rate benchmark: many matches, summary with CIs");
  auto* o_home = AddChoiceOption(c, "--home", &a->cli.yellow_controller, "home controller");
  auto* o_away = AddChoiceOption(c, "--away", &a->cli.blue_controller, "away controller");
  auto* o_matches =
      c->add_option("--matches", a->matches, "matches in the whole benchmark (default 10)")
          ->check(Within(1, 1000000));
  c->add_option("--jobs", a->jobs, "worker threads (default 1)")->check(Within(1, 256));
  auto* o_dur = c->add_option("--duration", a->cli.duration_s, "seconds per match (default 300)")
                    ->check(Within(0.001, 86400.0));
  auto* o_mode = AddChoiceOption(c, "--mode", &a->cli.mode, "observation source");
  auto* o_lat = c->add_option("--latency-ms", a->cli.latency_ms, "actuation latency (default 35)")
                    ->check(Within(0, 2000));
  auto* o_seed = c->add_option("--seed", a->seed, "base seed (default 1, or the config's seed:)")
                     ->check(SeedCheck());
  auto* o_out =
      c->add_option("--out", a->out, "JSONL file, one line per match, appended as each ends");
  auto* o_resume =
      c->add_flag("--resume", a->resume, "continue --out: play only the matches missing from it");
  auto* o_mixed = c->add_flag("--allow-mixed-builds", a->allow_mixed_builds,
                              "with --resume: keep the file's records of another build (the "
                              "summary lists the builds)");
  auto* o_inv =
      c->add_flag("--check-invariants", a->check_invariants,
                  "goal-rate bench: check the invariants of docs/RELIABILITY.md every frame; "
                  "a violation stops the bench (exit 1) naming the match");
  auto* o_rss = c->add_option("--rss-log", a->rss_log,
                              "goal-rate bench: a line 'matches_ended rss_kB' as each match ends "
                              "(resident memory, for soaks)");
  auto* o_strict = c->add_flag(
      "--strict", a->strict,
      "goal-rate bench: exit 3 when a match has a plausibility warning (records still written)");
  auto* o_shard = c->add_option("--shard", a->shard, "run shard i/N only (0 <= i < N)");
  c->add_option("--config", a->config, "YAML match config (scenario schema, no expect)");
  c->add_option("--camera", a->camera,
                "camera YAML, the keys of a camera: block; each key it sets wins over the "
                "config's (docs/notes/camera.md)");
  c->add_flag("--json", a->json, "print the summary as JSON");
  auto* o_drill = AddChoiceOption(c, "--drill", &a->drill, "a drill instead of matches");
  auto* o_trials = c->add_option("--trials", a->trials, "drill trials per controller (default 50)")
                       ->check(Within(1, 1000000));
  auto* o_limit =
      c->add_option("--time-limit", a->time_limit_s, "drill: seconds to score (default 8)")
          ->check(Within(0.1, 600.0));
  auto* o_plant = AddChoiceOption(c, "--plant", &a->plant, "posture drill: where the robot moves");
  auto ctl = std::make_shared<ControllerArgs>();
  AddControllerOptions(c, ctl.get());
  auto pat = std::make_shared<PatternArgs>();
  AddPatternOptions(c, pat.get());
  auto* o_sweep =
      c->add_option("--sweep", a->sweep,
                    "noise=0,1,2,4, latency=35,70, drop=0,0.2, bump=0,4 (px) or light=1,0.5 "
                    "(gain): goal rate per value");
  auto* o_plot =
      c->add_option("--plot", a->plot,
                    "PNG plot: --sweep, goals per match against the value; --drill posture, the "
                    "distribution of the time to posture");
  auto* o_vplot = c->add_option("--vision-plot", a->vision_plot,
                                "sweep: PNG plot of the vision's ball and robot error");
  c->callback([=] {
    *run = [=]() -> int {
      const bool drill = o_drill->count() > 0, sweep = o_sweep->count() > 0;
      Refuse(drill && sweep, "--drill and --sweep: choose one");
      Refuse((drill || sweep) && o_shard->count(), "--shard applies to the goal-rate bench only");
      Refuse((drill || sweep) && o_resume->count(), "--resume applies to the goal-rate bench only");
      Refuse((drill || sweep) && o_inv->count(),
             "--check-invariants applies to the goal-rate bench only");
      Refuse((drill || sweep) && o_rss->count(), "--rss-log applies to the goal-rate bench only");
      Refuse((drill || sweep) && o_strict->count(), "--strict applies to the goal-rate bench only");
      Refuse(drill && o_matches->count(), "--matches does not apply to --drill (use --trials)");
      Refuse(!drill && (o_trials->count() || o_limit->count()),
             "--trials and --time-limit apply to --drill only");
      Refuse(!(sweep || (drill && a->drill == DrillKind::kPosture)) && o_plot->count(),
             "--plot applies to --sweep and --drill posture only");
      Refuse(!sweep && o_vplot->count(), "--vision-plot applies to --sweep only");
      Refuse(o_resume->count() && !o_out->count(), "--resume needs --out FILE");
      Refuse(o_mixed->count() && !o_resume->count(),
             "--allow-mixed-builds applies to --resume only");
      Refuse(o_plant->count() && !(drill && a->drill == DrillKind::kPosture),
             "--plant applies to --drill posture only");
      bench::BenchOptions b;
      // Options given on the command line win over the config file.
      if (!a->config.empty()) {
        match::MatchOptions defaults;
        defaults.mode = match::Mode::kTruth;  // the bench's own default
        const io::MatchConfigFile f = io::LoadMatchConfigFile(a->config, defaults);
        b.match = f.options;
        b.config_hash = f.content_hash;
        if (f.seed && !o_seed->count()) a->seed = *f.seed;
      } else {
        b.match = a->cli;
      }
      if (o_home->count()) b.match.yellow_controller = a->cli.yellow_controller;
      if (o_away->count()) b.match.blue_controller = a->cli.blue_controller;
      if (o_dur->count()) b.match.duration_s = a->cli.duration_s;
      if (o_mode->count()) b.match.mode = a->cli.mode;
      if (o_lat->count()) b.match.latency_ms = a->cli.latency_ms;
      if (!a->camera.empty()) b.match.camera.MergeFrom(io::LoadCameraFile(a->camera));
      b.matches = a->matches;
      b.jobs = a->jobs;
      b.seed = a->seed;
      b.check_invariants = a->check_invariants;
      b.allow_mixed_builds = a->allow_mixed_builds;
      if (!a->shard.empty()) std::tie(b.shard_index, b.shard_count) = bench::ParseShard(a->shard);
      ApplyControllerOptions(*ctl, o_home->count() > 0, o_away->count() > 0, &b.match);
      b.match.patterns = ApplyPatternOptions(*pat, b.match.patterns);
      // Options, and patterns against the camera, vision and physics, before any match.
      WithPatternFiles(*pat, [&] { return match::BuildMatchConfig(b.match); });
      std::vector<std::string> inputs = ControllerInputs(*ctl);
      inputs.push_back(a->config);
      inputs.push_back(a->camera);
      for (const std::string& f : PatternInputs(*pat)) inputs.push_back(f);
      io::CheckOutputPath("--out", a->out, inputs);
      io::CheckOutputPath("--plot", a->plot, inputs, /*image=*/true);
      io::CheckOutputPath("--rss-log", a->rss_log, inputs);
      io::CheckOutputPath("--vision-plot", a->vision_plot, inputs, /*image=*/true);
      io::CheckDistinctOutputs({{"--out", a->out},
                                {"--plot", a->plot},
                                {"--vision-plot", a->vision_plot},
                                {"--rss-log", a->rss_log}});

      // Drills compare the home and the away controller (with their gains and rules).
      std::vector<bench::DrillEntry> entries = {
          {ChoiceName(b.match.yellow_controller), b.match.yellow_controller, b.match.settings[0]},
          {ChoiceName(b.match.blue_controller), b.match.blue_controller, b.match.settings[1]}};
      if (entries[0].label == entries[1].label) {
        entries[0].label = "home-" + entries[0].label;
        entries[1].label = "away-" + entries[1].label;
      }
      if (drill && a->drill == DrillKind::kPosture) {
        bench::PostureOptions d;
        d.plant = a->plant;
        d.trials = a->trials;
        d.jobs = a->jobs;
        d.seed = b.seed;
        if (o_limit->count()) d.time_limit_s = a->time_limit_s;
        d.entries = entries;
        d.base = b.match;
        // With controller files, the plot also shows the paper's gains, dashed.
        const bool with_paper =
            !a->plot.empty() &&
            (!ctl->home_config.empty() || !ctl->away_config.empty() || !ctl->fll.empty());
        if (with_paper) {
          for (auto& e : d.entries) e.label += "-tuned";
          for (auto e : bench::PaperEntries()) {
            e.label += "-paper";
            d.entries.push_back(e);
          }
        }
        const auto trials = bench::RunPostureDrill(d);
        const nlohmann::ordered_json j = bench::PostureJson(d, trials);
        if (!a->plot.empty()) {
          std::vector<report::EcdfSeries> series;
          for (std::size_t e = 0; e < d.entries.size(); ++e) {
            report::EcdfSeries s{d.entries[e].label, {}, e >= 2};
            for (const auto& t : trials[e])
              s.values.push_back(t.reached ? t.time_s : d.time_limit_s);
            series.push_back(s);
          }
          io::WriteImage(a->plot, report::DrawEcdfPlot(series,
                                                       std::string("time to posture (s), ") +
                                                           ChoiceName(d.plant) + " plant",
                                                       d.time_limit_s));
        }
        if (!a->out.empty()) io::WriteFileAtomic(a->out, j.dump(2) + "\n");
        if (a->json) {
          std::cout << j.dump(2) << "\n";
        } else {
          std::printf("posture drill, %s plant, %d trials, %.1f s limit\n", ChoiceName(d.plant),
                      d.trials, d.time_limit_s);
          for (const auto& e : d.entries) {
            const auto& x = j[e.label];
            std::printf(
                "  %-16s time to posture p50 %.2f s (95 %% %.2f .. %.2f), p90 %.2f s, "
                "success %.1f %%, final error p90 %.1f mm / %.1f deg\n",
                e.label.c_str(), x["time_to_posture_s"]["p50"].get<double>(),
                x["time_to_posture_s"]["p50_ci"][0].get<double>(),
                x["time_to_posture_s"]["p50_ci"][1].get<double>(),
                x["time_to_posture_s"]["p90"].get<double>(),
                100.0 * x["success_rate"].get<double>(),
                x["final_position_error_mm"]["p90"].get<double>(),
                x["final_heading_error_deg"]["p90"].get<double>());
          }
          const auto& pd = j["paired_difference_s"];
          std::printf("  paired difference (%s - %s): %+.3f s (95 %% %+.3f .. %+.3f)\n",
                      pd["first"].get<std::string>().c_str(),
                      pd["second"].get<std::string>().c_str(), pd["mean"].get<double>(),
                      pd["ci"][0].get<double>(), pd["ci"][1].get<double>());
        }
        return 0;
      }

      if (drill) {
        bench::DrillOptions d;
        d.mode = b.match.mode;
        d.trials = a->trials;
        d.jobs = a->jobs;
        d.seed = b.seed;
        d.time_limit_s = a->time_limit_s;
        d.base = b.match;
        d.entries = entries;
        const auto res = bench::RunDrill(d);
        const nlohmann::ordered_json j = bench::DrillJson(res);
        if (!a->out.empty()) io::WriteFileAtomic(a->out, j.dump(2) + "\n");
        if (a->json) {
          std::cout << j.dump(2) << "\n";
        } else {
          for (const auto& r : res) {
            std::printf(
                "drill shoot %-12s %d/%d goals within %.1f s: %.1f %% (Wilson 95 %% %.1f .. "
                "%.1f)\n",
                r.label.c_str(), r.goals, r.trials, d.time_limit_s, 100.0 * r.rate.estimate,
                100.0 * r.rate.lo, 100.0 * r.rate.hi);
          }
          if (j.contains("paired_difference")) {
            const auto& pd = j["paired_difference"];
            std::printf(
                "paired difference in the goal rate (%s - %s): %+.1f percentage points (paired t "
                "95 %% %+.1f .. %+.1f)\n",
                res[0].label.c_str(), res[1].label.c_str(),
                100.0 * pd["first_minus_second"].get<double>(), 100.0 * pd["ci95"][0].get<double>(),
                100.0 * pd["ci95"][1].get<double>());
          }
        }
        return 0;
      }

      if (sweep) {
        const bench::SweepOptions s = bench::ParseSweep(a->sweep, b);
        const auto points = bench::RunSweep(s);
        const nlohmann::ordered_json j = bench::SweepJson(s, points);
        if (!a->out.empty()) io::WriteFileAtomic(a->out, j.dump(2) + "\n");
        if (!a->plot.empty()) {
          std::vector<report::IntervalSeries> series(2);
          series[0].label = std::string("home ") + ChoiceName(b.match.yellow_controller);
          series[1].label = std::string("away ") + ChoiceName(b.match.blue_controller);
          for (const auto& p : points) {
            const auto& h = p.summary.home.goals_per_match;
            const auto& w = p.summary.away.goals_per_match;
            series[0].points.push_back({p.value, h.mean, h.lo, h.hi, h.shown});
            series[1].points.push_back({p.value, w.mean, w.lo, w.hi, w.shown});
          }
          io::WriteImage(a->plot, report::DrawIntervalPlot(series, bench::SweepAxisLabel(s),
                                                           "goals per match (95% CI)"));
        }
        if (!a->vision_plot.empty()) {
          std::vector<report::IntervalSeries> series(2);
          series[0].label = "ball";
          series[1].label = "robots";
          for (const auto& p : points) {
            const auto& e = p.ball_rmse_mm;
            const auto& r = p.robot_rmse_mm;
            series[0].points.push_back({p.value, e.mean, e.lo, e.hi, e.shown});
            series[1].points.push_back({p.value, r.mean, r.lo, r.hi, r.shown});
          }
          io::WriteImage(a->vision_plot, report::DrawIntervalPlot(series, bench::SweepAxisLabel(s),
                                                                  "vision error, RMS mm (95% CI)"));
        }
        if (a->json) {
          std::cout << j.dump(2) << "\n";
        } else {
          const std::string home =
              std::string("home ") + ChoiceName(b.match.yellow_controller) + ", goals/match";
          const std::string away =
              std::string("away ") + ChoiceName(b.match.blue_controller) + ", goals/match";
          std::printf("sweep of %s: %d matches of %g s at each value, %s mode\n",
                      bench::SweepAxisLabel(s).c_str(), b.matches, b.match.duration_s,
                      ChoiceName(b.match.mode));
          const std::string diff = "home - away, goals/match";
          const int wh = static_cast<int>(std::max<std::size_t>(home.size(), 20));
          const int wa = static_cast<int>(std::max<std::size_t>(away.size(), 20));
          const int wd = static_cast<int>(diff.size());
          std::printf("  %10s  %-*s  %-*s  %-*s  %s\n", "value", wh, home.c_str(), wa, away.c_str(),
                      wd, diff.c_str(), "ball error (RMS), mm");
          for (const auto& p : points) {
            std::printf("  %10g  %-*s  %-*s  %-*s  %s\n", p.value, wh,
                        bench::IntervalText(p.summary.home.goals_per_match).c_str(), wa,
                        bench::IntervalText(p.summary.away.goals_per_match).c_str(), wd,
                        bench::IntervalText(p.summary.difference, "%+.2f").c_str(),
                        bench::IntervalText(p.ball_rmse_mm, "%.1f").c_str());
          }
          std::printf(
              "  [95 %% CI]: goals per match exact Poisson (widened when overdispersed), the "
              "difference paired t; ball error: RMS per match, t-interval.\n");
        }
        return 0;
      }

      std::vector<match::MatchResult> results;
      std::vector<io::json> builds;  // --resume --allow-mixed-builds: the file's builds
      // Resident memory as each match ends, to show it flat over a long soak.
      std::unique_ptr<std::FILE, int (*)(std::FILE*)> rss(nullptr, &std::fclose);
      if (!a->rss_log.empty()) {
        rss.reset(std::fopen(a->rss_log.c_str(), "wb"));
        if (!rss) throw io::ConfigError("--rss-log " + a->rss_log + ": cannot open for writing");
      }
      int ended = 0;
      const bench::RecordSink sink = [&](const io::Record&) {
        if (!rss) return;
        ++ended;
        if (std::fprintf(rss.get(), "%d %ld\n", ended, bench::ResidentKb()) < 0 ||
            std::fflush(rss.get()) != 0) {
          throw io::ConfigError("--rss-log " + a->rss_log + ": write failed");
        }
      };
      if (!a->out.empty()) {
        bench::BenchFileRun fr = bench::RunBenchToFile(b, a->out, a->resume, sink);
        if (a->resume) {
          std::fprintf(stderr, "bench: %s: %d records kept, %d matches played\n", a->out.c_str(),
                       fr.reused, fr.played);
        }
        results = std::move(fr.results);
        builds = std::move(fr.builds);
      } else {
        results = bench::RunBench(b, sink);
      }
      // Every match of the shard is in `records` now (RunBenchToFile checked the kept
      // ones against this run), so none of the shard's is missing; the other shards'
      // are not this process's to report (merge does).
      const std::size_t played = results.size();
      std::string first_warning;
      for (const auto& r : results) {
        if (r.warnings.empty()) continue;
        first_warning = "match " + std::to_string(r.index) + ": " + r.warnings.front();
        break;
      }
      bench::BenchSummary summary = SummaryOf(std::move(results), {});
      summary.builds = std::move(builds);
      PrintSummary(summary, a->json);
      if (b.check_invariants) {
        std::fprintf(stderr, "invariants: 0 violations in %zu matches\n", played);
      }
      if (summary.warned > 0) {
        std::fprintf(stderr, "bench: warning: %d of %d matches with implausible vision, e.g. %s\n",
                     summary.warned, summary.matches, first_warning.c_str());
      }
      return a->strict && summary.warned > 0 ? 3 : 0;
    };
  });

  auto m = std::make_shared<MergeArgs>();
  CLI::App* mc = app.add_subcommand("merge", "Merge benchmark shards (JSONL) into one summary");
  mc->add_option("files", m->files, "JSONL shard files (with --design: also folders)")
      ->required()
      ->check(CLI::ExistingPath);
  mc->add_flag("--json", m->json, "print the summary as JSON");
  mc->add_flag("--partial", m->partial,
               "summarise even with matches of the run missing (marked \"partial\"); without "
               "it a merge with missing matches exits 1");
  auto* o_design = mc->add_option("--design", m->design,
                                  "the files are cells of this ablation design: print its report")
                       ->check(CLI::ExistingFile);
  auto* o_mplot = mc->add_option("--plot", m->plot, "with --design: PNG forest plot");
  mc->add_flag("--allow-mixed-builds", m->allow_mixed_builds,
               "merge records of different builds (run.build) or of no recorded build; the "
               "summary says so and lists the builds");
  mc->callback([=] {
    *run = [=]() -> int {
      if (o_design->count()) {
        return MergeAblation(m->design, m->files, m->json, m->plot, m->partial,
                             m->allow_mixed_builds);
      }
      Refuse(o_mplot->count() > 0, "--plot applies to merge --design only");
      for (const auto& f : m->files) {
        Refuse(std::filesystem::is_directory(f), f + ": a folder (ablation cells need --design)");
      }
      std::vector<bench::SourcedRecord> all;
      for (const auto& f : m->files) bench::AddSourcedRecords(io::ReadJsonl(f), f, &all);
      std::vector<std::int64_t> missing = bench::CheckRecords(all);
      if (!m->allow_mixed_builds) bench::CheckBuilds(all);
      std::vector<io::json> builds = bench::MixedBuilds(all);
      std::vector<match::MatchResult> results;
      for (auto& s : all) results.push_back(std::move(s.record.result));
      if (!missing.empty()) {
        std::fprintf(stderr, "merge: %zu of the run's matches are missing (first: %lld)%s\n",
                     missing.size(), static_cast<long long>(missing.front()),
                     m->partial ? "; partial summary" : "; --partial summarises the rest");
        // A summary of part of a run is not the run's: only on request, and marked.
        if (!m->partial) return 1;
      }
      bench::BenchSummary s = SummaryOf(std::move(results), missing);
      s.partial = !missing.empty();
      s.builds = std::move(builds);
      PrintSummary(s, m->json);
      return 0;
    };
  });
}

}  // namespace sb::tools
