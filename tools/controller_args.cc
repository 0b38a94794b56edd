#include "tools/controller_args.h"

#include <stdexcept>

#include "io/controller_io.h"
#include "io/rules_io.h"

namespace sb::tools {

void AddControllerOptions(CLI::App* app, ControllerArgs* a) {
  a->home_config_opt =
      app->add_option("--home-config", a->home_config,
                      "home controller file (controller, gains, fll), e.g. written by `tune`");
  a->away_config_opt = app->add_option("--away-config", a->away_config, "away controller file");
  app->add_option("--fll", a->fll,
                  "fuzzy rule base (.fll, or .fis) for every fuzzy side without one from a file");
}

void ApplyControllerOptions(const ControllerArgs& a, bool home_given, bool away_given,
                            match::MatchOptions* opt) {
  struct Side {
    const std::string& file;
    bool given;
    const char* flag;
    match::ControllerKind* kind;
    match::ControllerSettings* settings;
  };
  const Side sides[2] = {
      {a.home_config, home_given, "--home", &opt->yellow_controller, &opt->settings[0]},
      {a.away_config, away_given, "--away", &opt->blue_controller, &opt->settings[1]}};
  for (const Side& s : sides) {
    if (s.file.empty()) continue;
    const io::ControllerFile f = io::LoadControllerFile(s.file);
    if (s.given && *s.kind != f.kind) {
      throw std::invalid_argument(std::string(s.flag) + " " + ChoiceName(*s.kind) +
                                  " contradicts " + s.file + " (controller: " + ChoiceName(f.kind) +
                                  ")");
    }
    *s.kind = f.kind;
    *s.settings = f.settings;
  }
  if (!a.fll.empty()) {
    const controller::RuleBase rules = io::LoadRuleBase(a.fll);
    bool used = false;
    for (const Side& s : sides) {
      if (*s.kind == match::ControllerKind::kFuzzy && !s.settings->rules) {
        s.settings->rules = rules;
        used = true;
      }
    }
    if (!used) {
      throw std::invalid_argument("--fll: no fuzzy side without a rule base to give it to");
    }
  }
  // A bad rule base is refused now, not after the first match of a long run.
  for (const Side& s : sides) {
    const auto& r = s.settings->rules;
    controller::MakeMotionController(*s.kind, controller::MotionLimits{}, r ? &*r : nullptr,
                                     s.settings->gains, s.settings->arrival);
  }
}

}  // namespace sb::tools
