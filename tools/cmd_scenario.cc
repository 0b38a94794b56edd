// `soccerbench scenario FILE...`: runs scenario files and checks their
// expectations; exit 0 only when every scenario passes.
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "bench/scenario_check.h"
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
  std::string plot_dir;
  bool json = false;
};

}  // namespace

void AddScenarioCommand(CLI::App& app, Handler* run) {
  auto args = std::make_shared<ScenarioArgs>();
  CLI::App* c = app.add_subcommand("scenario", "Run scenario files and check their expectations");
  c->add_option("files", args->files, "scenario YAML files")->required();
  auto kind = std::make_shared<match::ControllerKind>(match::ControllerKind::kFuzzy);
  auto* o_ctl = AddChoiceOption(c, "--controller", kind.get(),
                                "motion controller of the team under test (else the file's)");
  c->add_flag("--json", args->json, "print a JSON array of outcomes");
  c->add_option("--plot", args->plot_dir, "write DIR/<scenario>.<controller>.png orbit plots")
      ->check(CLI::ExistingDirectory);
  c->callback([=] {
    if (o_ctl->count()) args->controller = *kind;
    *run = [=]() -> int {
      // Every file is loaded (and every bad one reported) before any is run.
      std::vector<match::Scenario> scenarios;
      int bad = 0;
      for (const std::string& file : args->files) {
        try {
          scenarios.push_back(io::LoadScenario(file));
        } catch (const io::ConfigError& e) {
          std::cerr << "soccerbench: " << e.what() << "\n";
          ++bad;
        }
      }
      if (bad > 0) return 2;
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
      nlohmann::json out = nlohmann::json::array();
      for (match::Scenario& s : scenarios) {
        const std::string& file = s.file;
        if (args->controller) match::SetTestController(&s, *args->controller);
        const match::MatchConfig cfg = match::BuildMatchConfig(s.options);
        bench::ScenarioProbe probe(s.expect, cfg.sim.field, cfg.sim.robot);
        report::TrajectoryRecorder traj;
        match::ObserverList observers;
        observers.Add(&probe);
        if (!args->plot_dir.empty()) observers.Add(&traj);
        const match::MatchResult r = match::RunMatch(cfg, s.seed, &observers);
        const bench::ScenarioOutcome o = bench::Evaluate(s, r, probe);
        const std::string ctl = ChoiceName(o.controller);
        if (!args->plot_dir.empty()) {
          io::WriteImage(args->plot_dir + "/" + o.name + "." + ctl + ".png",
                         report::DrawOrbitPlot(traj, cfg.sim.field, cfg.sim.robot, cfg.sim.ball,
                                               o.name + " [" + ctl + "]"));
        }
        all = all && o.passed;
        if (args->json) {
          out.push_back({{"scenario", o.name},
                         {"file", file},
                         {"controller", ctl},
                         {"passed", o.passed},
                         {"expected_failure", o.expected_failure},
                         {"expectations_met", o.expectations_met},
                         {"checks", bench::ChecksJson<nlohmann::json>(o)},
                         {"score", {{"yellow", r.home.goals}, {"blue", r.away.goals}}},
                         {"timing", {{"wall_s", r.timing.wall_s}}}});
        } else {
          const char* verdict = o.expected_failure ? (o.passed ? "XFAIL" : "XPASS (unexpected)")
                                                   : (o.passed ? "PASS" : "FAIL");
          std::cout << verdict << "  " << o.name << " [" << ctl << ", "
                    << ChoiceName(s.options.mode) << "]";
          if (o.expected_failure) std::cout << "  (expected to fail with " << ctl << ")";
          std::cout << "\n" << bench::ChecksText(o);
        }
      }
      if (args->json) std::cout << out.dump(2) << "\n";
      return all ? 0 : 1;
    };
  });
}

}  // namespace sb::tools
