// `soccerbench bench` (goal-rate benchmark, drill, sweep) and `soccerbench
// merge` (shards -> the same summary).
#include <fstream>
#include <iostream>
#include <memory>

#include "match/bench.h"
#include "match/scenario.h"
#include "match/summary.h"
#include "match/trajectory.h"
#include "match/yaml_util.h"
#include "tools/commands.h"

namespace sb::tools {
namespace {

struct BenchArgs {
  std::string home = "fuzzy", away = "proportional", mode = "truth";
  int matches = 10, jobs = 1, latency_ms = 35;
  double duration_s = 300.0;
  std::uint64_t seed = 1;
  std::string out, shard, drill, sweep, plot, config;
  bool json = false;
  int trials = 50;
  double time_limit_s = 8.0;
};

struct MergeArgs {
  std::vector<std::string> files;
  bool json = false;
};

void PrintSummary(const match::BenchSummary& s, bool json) {
  if (json) {
    std::cout << match::ToJson(s).dump(2) << "\n";
  } else {
    std::cout << match::HumanSummary(s);
  }
}

}  // namespace

void AddBenchCommands(CLI::App& app, Handler* run) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* c = app.add_subcommand("bench", "Goal-rate benchmark: many matches, summary with CIs");
  auto* o_home = c->add_option("--home", a->home, "home controller")
                     ->check(CLI::IsMember({"fuzzy", "proportional"}));
  auto* o_away = c->add_option("--away", a->away, "away controller")
                     ->check(CLI::IsMember({"fuzzy", "proportional"}));
  c->add_option("--matches", a->matches, "matches in the whole benchmark (default 10)")
      ->check(CLI::Range(1, 1000000));
  c->add_option("--jobs", a->jobs, "worker threads (default 1)")->check(CLI::Range(1, 256));
  auto* o_dur = c->add_option("--duration", a->duration_s, "seconds per match (default 300)")
                    ->check(CLI::Range(0.001, 86400.0));
  auto* o_mode = c->add_option("--mode", a->mode, "truth (default) | vision")
                     ->check(CLI::IsMember({"vision", "truth"}));
  auto* o_lat = c->add_option("--latency-ms", a->latency_ms, "actuation latency (default 35)")
                    ->check(CLI::Range(0, 2000));
  c->add_option("--seed", a->seed, "base seed (default 1)");
  c->add_option("--out", a->out, "JSONL file, one line per match");
  c->add_option("--shard", a->shard, "run shard i/N only (0 <= i < N)");
  c->add_option("--config", a->config, "YAML match config (scenario schema, no expect)");
  c->add_flag("--json", a->json, "print the summary as JSON");
  c->add_option("--drill", a->drill, "shoot: the shooting drill instead of matches")
      ->check(CLI::IsMember({"shoot"}));
  c->add_option("--trials", a->trials, "drill trials per controller (default 50)")
      ->check(CLI::Range(1, 1000000));
  c->add_option("--time-limit", a->time_limit_s, "drill: seconds to score (default 8)")
      ->check(CLI::Range(0.1, 600.0));
  c->add_option("--sweep", a->sweep, "noise=0,1,2,4 or latency=35,70,...: goal rate per value");
  c->add_option("--plot", a->plot, "sweep: PNG plot");
  c->callback([=] {
    *run = [=]() -> int {
      match::BenchOptions b;
      // Options given on the command line win over the config file.
      const bool file = !a->config.empty();
      if (file) b.match = match::LoadMatchOptionsFile(a->config);
      if (!file || o_home->count()) b.match.yellow_controller = a->home;
      if (!file || o_away->count()) b.match.blue_controller = a->away;
      if (!file || o_dur->count()) b.match.duration_s = a->duration_s;
      if (!file || o_mode->count()) b.match.mode = match::ParseMode(a->mode);
      if (!file || o_lat->count()) b.match.latency_ms = a->latency_ms;
      b.matches = a->matches;
      b.jobs = a->jobs;
      b.seed = a->seed;
      if (!a->shard.empty()) std::tie(b.shard_index, b.shard_count) = match::ParseShard(a->shard);
      match::Validate(b.match);

      if (!a->drill.empty()) {
        match::DrillOptions d;
        d.mode = b.match.mode;
        d.trials = a->trials;
        d.jobs = a->jobs;
        d.seed = a->seed;
        d.time_limit_s = a->time_limit_s;
        d.base = b.match;
        d.controllers = {a->home};
        if (a->away != a->home) d.controllers.push_back(a->away);
        const auto res = match::RunDrill(d);
        const nlohmann::ordered_json j = match::DrillJson(res);
        if (!a->out.empty()) match::WriteFileAtomic(a->out, j.dump(2) + "\n");
        if (a->json) {
          std::cout << j.dump(2) << "\n";
        } else {
          for (const auto& r : res) {
            std::printf(
                "drill shoot %-12s %d/%d goals within %.1f s: %.1f %% (Wilson 95 %% %.1f .. "
                "%.1f)\n",
                r.controller.c_str(), r.goals, r.trials, d.time_limit_s, 100.0 * r.rate.estimate,
                100.0 * r.rate.lo, 100.0 * r.rate.hi);
          }
          if (j.contains("paired_difference")) {
            std::cout << "paired difference (first - second): " << j["paired_difference"].dump()
                      << "\n";
          }
        }
        return 0;
      }

      if (!a->sweep.empty()) {
        const match::SweepOptions s = match::ParseSweep(a->sweep, b);
        const auto points = match::RunSweep(s);
        const nlohmann::ordered_json j = match::SweepJson(s, points);
        if (!a->out.empty()) match::WriteFileAtomic(a->out, j.dump(2) + "\n");
        if (!a->plot.empty()) match::WriteImage(a->plot, match::DrawSweepPlot(s, points));
        if (a->json) {
          std::cout << j.dump(2) << "\n";
        } else {
          std::printf("%10s  %-28s  %-28s  %-24s\n", s.parameter.c_str(),
                      ("home " + a->home + " goals/match").c_str(),
                      ("away " + a->away + " goals/match").c_str(), "difference");
          for (const auto& p : points) {
            const auto& h = p.summary.home.goals_per_match;
            const auto& w = p.summary.away.goals_per_match;
            const auto& d = p.summary.difference;
            std::printf(
                "%10g  %5.2f [%5.2f, %5.2f]          %5.2f [%5.2f, %5.2f]          %5.2f [%5.2f, "
                "%5.2f]\n",
                p.value, h.mean, h.lo, h.hi, w.mean, w.lo, w.hi, d.mean, d.lo, d.hi);
          }
        }
        return 0;
      }

      std::unique_ptr<std::ofstream> out;
      std::string tmp;
      if (!a->out.empty()) {
        tmp = match::TempPathFor(a->out);
        out = std::make_unique<std::ofstream>(tmp, std::ios::binary);
        if (!*out) throw match::ConfigError(a->out + ": cannot open for writing");
      }
      const auto results = match::RunBench(b, [&](const match::MatchResult& r) {
        if (out) {
          *out << match::JsonlLine(r);
          out->flush();
        }
      });
      if (out) {
        out->close();
        if (!*out) throw match::ConfigError(a->out + ": write failed");
        match::CommitTemp(tmp, a->out);
      }
      PrintSummary(match::Summarize(results), a->json);
      return 0;
    };
  });

  auto m = std::make_shared<MergeArgs>();
  CLI::App* mc = app.add_subcommand("merge", "Merge benchmark shards (JSONL) into one summary");
  mc->add_option("files", m->files, "JSONL shard files")->required()->check(CLI::ExistingFile);
  mc->add_flag("--json", m->json, "print the summary as JSON");
  mc->callback([=] {
    *run = [=]() -> int {
      std::vector<match::MatchResult> all;
      for (const auto& f : m->files) {
        auto r = match::ReadJsonl(f);
        all.insert(all.end(), r.begin(), r.end());
      }
      PrintSummary(match::Summarize(all), m->json);
      return 0;
    };
  });
}

}  // namespace sb::tools
