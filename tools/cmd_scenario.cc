// `soccerbench scenario FILE...`: runs scenario files over their seeds and checks their
// expectations as rates; exit 0 only when every scenario passes.
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "bench/invariants.h"
#include "bench/parallel.h"
#include "bench/scenario_check.h"
#include "bench/stats.h"
#include "io/files.h"
#include "io/scenario_io.h"
#include "match/match.h"
#include "report/trajectory.h"
#include "tools/commands.h"

namespace sb::tools {
namespace {

struct ScenarioArgs {
  std::vector<std::string> files;
  std::optional<match::ControllerKind> controller;
  std::optional<int> seeds;
  int jobs = 1;
  std::string plot_dir;
  bool json = false;
  bool check_invariants = false;
  bool list = false;
};

// One seed's match, checked.
struct SeedRun {
  std::uint64_t seed = 0;
  bench::ScenarioOutcome outcome;
  int goals[2] = {0, 0};  // yellow, blue
  long violations = 0;
  std::vector<std::string> first_violations;
  double wall_s = 0.0;
};

// --seeds N must still let every min_rate of the file pass (as the file's seeds: must).
void CheckSeedsOverride(const match::Scenario& s, int seeds) {
  const double most = bench::Wilson(seeds, seeds).lo;
  for (const auto& [check, min] : s.min_rate) {
    if (min > most + 1e-12) {
      throw io::ConfigError("--seeds " + std::to_string(seeds) + ": " + s.file + "'s min_rate." +
                            check + " " + std::to_string(min) + " cannot pass with " +
                            std::to_string(seeds) + " seeds (Wilson 95 % lower bound of " +
                            std::to_string(seeds) + "/" + std::to_string(seeds) + ": " +
                            std::to_string(most) + ")");
    }
  }
}

// --list: what each file sets up and checks, without playing it (the README's scenario
// table is generated from this).
int ListScenarios(const std::vector<match::Scenario>& scenarios, bool json) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const match::Scenario& s : scenarios) {
    const match::ControllerKind controller =
        s.test_team == TeamColor::kYellow ? s.options.yellow_controller : s.options.blue_controller;
    std::vector<std::string> xfail;
    for (const auto& [kind, checks] : s.expect_fail_with) xfail.push_back(ChoiceName(kind));
    const std::vector<std::string> checks = match::CheckNames(s.expect);
    if (json) {
      out.push_back({{"scenario", s.name},
                     {"file", s.file},
                     {"description", s.description},
                     {"mode", ChoiceName(s.options.mode)},
                     {"controller", ChoiceName(controller)},
                     {"seeds", s.seeds},
                     {"duration_s", s.options.duration_s},
                     {"checks", checks},
                     {"expect_fail_with", xfail}});
      continue;
    }
    std::string joined;
    for (const std::string& c : checks) joined += (joined.empty() ? "" : ", ") + c;
    std::string fails;
    for (const std::string& x : xfail) fails += (fails.empty() ? "" : ", ") + x;
    std::cout << "| `" << s.name << "` | " << s.description << " | " << ChoiceName(s.options.mode)
              << " | " << s.seeds << " | " << s.options.duration_s << " s | " << joined << " | "
              << (fails.empty() ? "—" : fails) << " |\n";
  }
  if (json) std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

void AddScenarioCommand(CLI::App& app, Handler* run) {
  auto args = std::make_shared<ScenarioArgs>();
  CLI::App* c = app.add_subcommand(
      "scenario",
      "Run scenario files over their seeds and check their expectations. A check passes when it "
      "holds in every seed, or, with a min_rate, when the Wilson 95 % lower bound of "
      "passes/seeds is at least min_rate; a scenario passes when exactly the checks "
      "expect_fail_with names for the controller fail (docs/notes/scenarios.md)");
  c->add_option("files", args->files, "scenario YAML files")->required();
  auto kind = std::make_shared<match::ControllerKind>(match::ControllerKind::kFuzzy);
  auto* o_ctl = AddChoiceOption(c, "--controller", kind.get(),
                                "motion controller of the team under test (else the file's)");
  auto seeds = std::make_shared<int>(1);
  auto* o_seeds = c->add_option("--seeds", *seeds,
                                "run N seeds instead of each file's `seeds:` (seed 0 is the "
                                "file's `seed:`; to measure deadlines and rates)")
                      ->check(Within(1, 10000));
  auto* o_jobs =
      c->add_option("--jobs", args->jobs, "seeds run at once (default 1)")->check(Within(1, 256));
  auto* o_inv = c->add_flag(
      "--check-invariants", args->check_invariants,
      "also check finiteness, containment, overlaps, wheel limits, score and vision ids "
      "every frame of every seed (bench/invariants.h); a violation fails the scenario");
  c->add_flag("--json", args->json, "print a JSON array of outcomes");
  auto* o_plot = c->add_option("--plot", args->plot_dir,
                               "write DIR/<scenario>.<controller>.png orbit plots (of seed 0)")
                     ->check(CLI::ExistingDirectory);
  c->add_flag("--list", args->list,
              "load and check the files, play nothing: one Markdown table row per scenario "
              "(name, description, mode, seeds, duration, checks, controllers it must fail "
              "with); with --json, an array")
      ->excludes(o_jobs)
      ->excludes(o_inv)
      ->excludes(o_plot)
      ->excludes(o_seeds);
  c->callback([=] {
    if (o_ctl->count()) args->controller = *kind;
    if (o_seeds->count()) args->seeds = *seeds;
    *run = [=]() -> int {
      // Every file is loaded (and every bad one reported) before any is run.
      std::vector<match::Scenario> scenarios;
      int bad = 0;
      for (const std::string& file : args->files) {
        try {
          scenarios.push_back(io::LoadScenario(file));
          if (args->seeds) {
            CheckSeedsOverride(scenarios.back(), *args->seeds);
            scenarios.back().seeds = *args->seeds;
          }
        } catch (const io::ConfigError& e) {
          std::cerr << "soccerbench: " << e.what() << "\n";
          ++bad;
        }
      }
      if (bad > 0) return 2;
      if (args->list) {
        if (args->controller) {
          for (match::Scenario& s : scenarios) match::SetTestController(&s, *args->controller);
        }
        return ListScenarios(scenarios, args->json);
      }
      // Two scenarios of one name would write one plot.
      if (!args->plot_dir.empty()) {
        for (std::size_t i = 0; i < scenarios.size(); ++i) {
          for (std::size_t j = 0; j < i; ++j) {
            if (scenarios[i].name == scenarios[j].name) {
              throw io::ConfigError(scenarios[i].file + ": name '" + scenarios[i].name +
                                    "' is also " + scenarios[j].file +
                                    "'s (--plot would write one file for both)");
            }
          }
        }
      }
      bool all = true;
      nlohmann::ordered_json out = nlohmann::ordered_json::array();
      for (match::Scenario& s : scenarios) {
        if (args->controller) match::SetTestController(&s, *args->controller);
        const match::MatchConfig cfg = match::BuildMatchConfig(s.options);
        const match::ControllerKind controller = s.test_team == TeamColor::kYellow
                                                     ? s.options.yellow_controller
                                                     : s.options.blue_controller;
        const std::string ctl = ChoiceName(controller);
        report::TrajectoryRecorder traj;
        auto play = [&](int k) {
          SeedRun run;
          run.seed = match::ScenarioSeed(s.seed, k);
          bench::ScenarioProbe probe(s.expect, cfg.sim.field, cfg.sim.robot);
          std::optional<bench::InvariantChecker> check;
          match::ObserverList observers;
          observers.Add(&probe);
          if (args->check_invariants) observers.Add(&check.emplace(cfg.sim));
          if (k == 0 && !args->plot_dir.empty()) observers.Add(&traj);
          const auto t0 = std::chrono::steady_clock::now();
          const match::MatchResult r = match::RunMatch(cfg, run.seed, &observers);
          run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          run.outcome = bench::Evaluate(s, r, probe);
          run.goals[0] = r.home.color == TeamColor::kYellow ? r.home.goals : r.away.goals;
          run.goals[1] = r.home.color == TeamColor::kYellow ? r.away.goals : r.home.goals;
          if (check) {
            run.violations = check->count();
            run.first_violations = check->violations();
          }
          return run;
        };
        const std::vector<SeedRun> runs =
            bench::RunParallel<SeedRun>(s.seeds, args->jobs, play, [](int, const SeedRun&) {});
        // Tallied in seed order, whatever order the workers finished in.
        bench::ScenarioTally tally(s, controller);
        double wall_s = 0.0;
        for (const SeedRun& run : runs) {
          tally.Add(run.seed, run.outcome);
          if (args->check_invariants) {
            tally.AddViolations(run.seed, run.violations, run.first_violations);
          }
          wall_s += run.wall_s;
        }
        const bench::ScenarioRates rates = tally.Finish();
        if (!args->plot_dir.empty()) {
          io::WriteImage(args->plot_dir + "/" + s.name + "." + ctl + ".png",
                         report::DrawOrbitPlot(traj, cfg.sim.field, cfg.sim.robot, cfg.sim.ball,
                                               s.name + " [" + ctl + "]"));
        }
        all = all && rates.passed;
        if (args->json) {
          nlohmann::ordered_json j = {{"scenario", s.name},
                                      {"file", s.file},
                                      {"controller", ctl},
                                      {"mode", ChoiceName(s.options.mode)}};
          j.update(bench::RatesJson<nlohmann::ordered_json>(rates));
          nlohmann::ordered_json per_seed = nlohmann::ordered_json::array();
          for (const SeedRun& run : runs) {
            std::vector<std::string> failed;
            nlohmann::ordered_json values = nlohmann::ordered_json::object();
            for (const auto& ch : run.outcome.checks) {
              if (!ch.passed) failed.push_back(ch.name);
              if (ch.value) {
                values[ch.name] = *ch.value;
              } else if (!ch.unit.empty()) {
                values[ch.name] = nullptr;  // measured nothing (e.g. no goal)
              }
            }
            per_seed.push_back({{"seed", run.seed},
                                {"score", {{"yellow", run.goals[0]}, {"blue", run.goals[1]}}},
                                {"failed", failed},
                                {"values", values}});
          }
          j["runs"] = per_seed;
          j["timing"] = {{"wall_s", wall_s}};
          out.push_back(j);
        } else {
          std::cout << bench::RatesText(rates, ChoiceName(s.options.mode));
        }
      }
      if (args->json) std::cout << out.dump(2) << "\n";
      return all ? 0 : 1;
    };
  });
}

}  // namespace sb::tools
