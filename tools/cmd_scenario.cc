// `soccerbench scenario FILE...`: runs scenario files and checks their
// expectations; exit 0 only when every scenario passes.
#include <iostream>
#include <memory>

#include "match/match.h"
#include "match/scenario.h"
#include "match/trajectory.h"
#include "tools/commands.h"

namespace sb::tools {
namespace {

struct ScenarioArgs {
  std::vector<std::string> files;
  std::string controller;
  std::string plot_dir;
  bool json = false;
};

}  // namespace

void AddScenarioCommand(CLI::App& app, Handler* run) {
  auto args = std::make_shared<ScenarioArgs>();
  CLI::App* c = app.add_subcommand("scenario", "Run scenario files and check their expectations");
  c->add_option("files", args->files, "scenario YAML files")->required();
  c->add_option("--controller", args->controller,
                "motion controller of the team under test (default: the file's)")
      ->check(CLI::IsMember({"fuzzy", "proportional"}));
  c->add_flag("--json", args->json, "print a JSON array of outcomes");
  c->add_option("--plot", args->plot_dir, "write DIR/<scenario>.<controller>.png orbit plots")
      ->check(CLI::ExistingDirectory);
  c->callback([=] {
    *run = [=]() -> int {
      bool all = true;
      nlohmann::json out = nlohmann::json::array();
      for (const std::string& file : args->files) {
        match::Scenario s = match::LoadScenario(file);
        if (!args->controller.empty()) match::SetTestController(&s, args->controller);
        const match::MatchConfig cfg = match::BuildMatchConfig(s.options);
        match::ScenarioProbe probe(s.expect, cfg.sim.field.HalfLength(), cfg.sim.field.HalfWidth(),
                                   cfg.sim.field.goal_depth_m);
        match::TrajectoryRecorder traj;
        match::ObserverList observers;
        observers.Add(&probe);
        if (!args->plot_dir.empty()) observers.Add(&traj);
        const match::MatchResult r = match::RunMatch(cfg, s.seed, &observers);
        const match::ScenarioOutcome o = match::Evaluate(s, r, probe);
        if (!args->plot_dir.empty()) {
          match::WriteImage(args->plot_dir + "/" + o.name + "." + o.controller + ".png",
                            match::DrawOrbitPlot(traj, cfg.sim.field, cfg.sim.robot,
                                                 o.name + " [" + o.controller + "]"));
        }
        all = all && o.passed;
        if (args->json) {
          nlohmann::json checks = nlohmann::json::array();
          for (const auto& ch : o.checks) {
            checks.push_back(
                {{"check", ch.name}, {"passed", ch.passed}, {"measured", ch.measured}});
          }
          out.push_back({{"scenario", o.name},
                         {"file", file},
                         {"controller", o.controller},
                         {"passed", o.passed},
                         {"expected_failure", o.expected_failure},
                         {"expectations_met", o.expectations_met},
                         {"checks", checks},
                         {"score", {{"yellow", r.home.goals}, {"blue", r.away.goals}}},
                         {"wall_s", r.wall_s}});
        } else {
          const char* verdict = o.expected_failure ? (o.passed ? "XFAIL" : "XPASS (unexpected)")
                                                   : (o.passed ? "PASS" : "FAIL");
          std::cout << verdict << "  " << o.name << " [" << o.controller << ", "
                    << match::ModeName(s.options.mode) << "]";
          if (o.expected_failure) std::cout << "  (expected to fail with " << o.controller << ")";
          std::cout << "\n";
          for (const auto& ch : o.checks) {
            std::cout << "    " << (ch.passed ? "ok   " : "FAIL ") << ch.name << ": " << ch.measured
                      << "\n";
          }
        }
      }
      if (args->json) std::cout << out.dump(2) << "\n";
      return all ? 0 : 1;
    };
  });
}

}  // namespace sb::tools
