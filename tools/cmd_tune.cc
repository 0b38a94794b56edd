// `soccerbench tune`: NLopt BOBYQA over one controller's parameters on training
// seeds, scored on held-out seeds; writes a controller file (and, for the fuzzy
// controller, its reshaped rule base) that `match` and `bench` load.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "bench/progress.h"
#include "bench/tune.h"
#include "io/controller_io.h"
#include "io/files.h"
#include "tools/commands.h"

namespace sb::tools {
namespace {

// What the objective measures, with its unit, and a value of it in that unit.
struct ObjectiveUnit {
  const char* what;
  const char* unit;
  double scale;
  int decimals;
};

ObjectiveUnit UnitOf(bench::TuneObjective o) {
  switch (o) {
    case bench::TuneObjective::kPosture:
      return {"mean time to posture", "s", 1.0, 3};
    case bench::TuneObjective::kShoot:
      return {"shooting-drill failure rate", "%", 100.0, 1};
    case bench::TuneObjective::kGoals:
      return {"minus the goal difference against the other controller", "goals/match", 1.0, 3};
  }
  return {"objective", "", 1.0, 4};
}

// The unit of a tuned parameter (bench/tune.cc's names; controller/subcontrollers.h).
const char* ParameterUnit(const std::string& name) {
  if (name == "k_d") return "(cm/s)/cm";
  if (name == "k_a" || name == "k_a_turn") return "(cm/s)/deg";
  const auto ends = [&](const std::string& tail) {
    return name.size() >= tail.size() &&
           name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (ends("_cmps")) return "cm/s";
  if (ends("_cm")) return "cm";
  if (ends("_deg")) return "deg";
  if (ends("_per_s")) return "1/s";
  return "";
}

struct TuneArgs {
  bench::TuneOptions t;
  std::string out;
  bool json = false;
};

}  // namespace

void AddTuneCommand(CLI::App& app, Handler* run) {
  auto a = std::make_shared<TuneArgs>();
  a->t.base.mode = match::Mode::kTruth;
  a->t.base.duration_s = 60.0;  // goals objective: one-minute matches
  CLI::App* c = app.add_subcommand(
      "tune", "Optimise one controller's parameters (NLopt BOBYQA) with a fixed budget");
  // Required: no default to print (AddChoiceOption's help names one).
  AddChoiceOption(c, "--controller", &a->t.kind, "")
      ->required()
      ->description("the controller to tune (" + ChoiceList<match::ControllerKind>() + ")");
  AddChoiceOption(c, "--objective", &a->t.objective, "what is minimised");
  AddChoiceOption(c, "--plant", &a->t.plant, "posture objective: where the robot moves");
  c->add_option("--budget", a->t.budget, "objective evaluations (default 200), the same for both")
      ->check(Within(1, 100000));
  c->add_option("--jobs", a->t.jobs, "threads for one evaluation's trials (default 1)")
      ->check(Within(1, 256));
  c->add_option("--seed", a->t.seed, "base seed: training and held-out seeds derive from it")
      ->check(SeedCheck());
  c->add_option("--train-trials", a->t.train_trials, "trials (matches) per evaluation (default 40)")
      ->check(Within(1, 100000));
  c->add_option("--test-trials", a->t.test_trials, "held-out trials (matches) (default 200)")
      ->check(Within(1, 100000));
  c->add_option("--out", a->out, "controller file to write (YAML; fuzzy: also <stem>.fll)")
      ->required();
  c->add_flag("--json", a->json, "print the result as JSON");
  c->callback([=] {
    *run = [=]() -> int {
      // Check the outputs before a long run (the fuzzy rule base goes beside --out).
      const std::filesystem::path out(a->out);
      const std::string fll_out = (out.parent_path() / (out.stem().string() + ".fll")).string();
      io::CheckOutputPath("--out", a->out, std::vector<std::string>{});
      io::CheckOutputPath("--out (rule base)", fll_out, std::vector<std::string>{});
      io::CheckDistinctOutputs({{"--out", a->out}, {"--out (rule base)", fll_out}});
      bench::ProgressLine progress(a->t.budget, "evaluations");  // drawn on a terminal only
      const bench::TuneResult r = bench::RunTune(a->t, [&](int, double y, double best) {
        char note[64];
        std::snprintf(note, sizeof note, "last %.4f  best %.4f", y, best);
        progress.Tick(note);
      });
      progress.Finish();
      io::ControllerFile f;
      f.kind = a->t.kind;
      f.settings = r.settings;
      if (r.settings.rules) {
        const std::filesystem::path fll = out.parent_path() / (out.stem().string() + ".fll");
        io::WriteFileAtomic(fll.string(), r.settings.rules->text);
        f.fll_path = fll.filename().string();
      }
      std::string comment = std::string("soccerbench tune --controller ") + ChoiceName(a->t.kind) +
                            " --objective " + ChoiceName(a->t.objective) + " --budget " +
                            std::to_string(a->t.budget) + " --seed " + std::to_string(a->t.seed);
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "\nobjective on held-out seeds: paper %.4f, tuned %.4f (%d evaluations, %s)",
                    r.test_start, r.test_best, r.evaluations, r.stop_reason.c_str());
      comment += buf;
      io::WriteFileAtomic(a->out, io::ControllerFileYaml(f, comment));
      nlohmann::ordered_json j = {{"controller", ChoiceName(a->t.kind)},
                                  {"objective", ChoiceName(a->t.objective)},
                                  {"budget", a->t.budget},
                                  {"free_parameters", r.parameters.size()},
                                  {"evaluations", r.evaluations},
                                  {"stop", r.stop_reason}};
      for (std::size_t i = 0; i < r.parameters.size(); ++i) {
        j["parameters"][r.parameters[i].name] = {
            {"paper", r.parameters[i].start},
            {"tuned", r.best[i]},
            {"bounds", {r.parameters[i].lo, r.parameters[i].hi}}};
      }
      j["train"] = {{"paper", r.train_start}, {"tuned", r.train_best}};
      j["held_out"] = {{"paper", r.test_start}, {"tuned", r.test_best}};
      j["out"] = a->out;
      if (a->json) {
        std::cout << j.dump(2) << "\n";
      } else {
        const ObjectiveUnit u = UnitOf(a->t.objective);
        std::printf(
            "Tuned the %s controller for the %s objective (%s, %s; lower is better): %zu free "
            "parameters, %d evaluations, stopped: %s.\n",
            ChoiceName(a->t.kind), ChoiceName(a->t.objective), u.what, u.unit, r.parameters.size(),
            r.evaluations, r.stop_reason.c_str());
        std::printf("  %-18s %10s %10s  %-11s %s\n", "parameter", "paper", "tuned", "unit",
                    "bounds");
        for (std::size_t i = 0; i < r.parameters.size(); ++i) {
          const auto& p = r.parameters[i];
          std::printf("  %-18s %10.4f %10.4f  %-11s [%g, %g]\n", p.name.c_str(), p.start, r.best[i],
                      ParameterUnit(p.name), p.lo, p.hi);
        }
        const int d = u.decimals;
        std::printf(
            "  %s, paper -> tuned: training seeds %.*f -> %.*f %s, held-out seeds %.*f -> "
            "%.*f %s\n",
            u.what, d, u.scale * r.train_start, d, u.scale * r.train_best, u.unit, d,
            u.scale * r.test_start, d, u.scale * r.test_best, u.unit);
        std::printf("  Wrote %s.\n", a->out.c_str());
      }
      return 0;
    };
  });
}

}  // namespace sb::tools
