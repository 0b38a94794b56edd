#include "io/controller_io.h"

#include <filesystem>
#include <sstream>

#include "io/rules_io.h"
#include "io/yaml_util.h"

namespace sb::io {

ControllerFile LoadControllerFile(const std::string& path) {
  StrictMap m(LoadYamlFile(path), path);
  ControllerFile f;
  if (!m.Has("controller")) m.Fail(m.Raw("controller"), "controller", "is missing");
  m.GetChoice("controller", &f.kind);
  {
    StrictMap g = m.Child("gains");
    controller::MotionGains& k = f.settings.gains;
    g.Get("k_d", &k.k_d);
    g.Get("k_a", &k.k_a);
    g.Get("k_a_turn", &k.k_a_turn);
    g.Get("creep_speed_cmps", &k.creep_speed_cmps);
    g.Get("creep_gain_per_s", &k.creep_gain_per_s);
    g.Get("arrive_radius_cm", &k.arrive_radius_cm);
    g.Finish();
    try {
      k.Validate();
    } catch (const std::invalid_argument& e) {
      m.Fail(m.Raw("gains"), "gains", e.what());
    }
  }
  m.Get("fll", &f.fll_path);
  m.Finish();
  if (!f.fll_path.empty()) {
    if (f.kind != match::ControllerKind::kFuzzy) {
      m.Fail(m.Raw("fll"), "fll", "only a fuzzy controller has a rule base");
    }
    std::filesystem::path p(f.fll_path);
    if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
    f.settings.rules = LoadRuleBase(p.string());
  }
  return f;
}

std::string ControllerFileYaml(const ControllerFile& f, const std::string& comment) {
  std::ostringstream o;
  o.precision(17);
  if (!comment.empty()) {
    std::istringstream lines(comment);
    for (std::string l; std::getline(lines, l);) o << "# " << l << "\n";
  }
  const controller::MotionGains& g = f.settings.gains;
  o << "controller: " << ChoiceName(f.kind) << "\n"
    << "gains:\n"
    << "  k_d: " << g.k_d << "\n"
    << "  k_a: " << g.k_a << "\n"
    << "  k_a_turn: " << g.k_a_turn << "\n"
    << "  creep_speed_cmps: " << g.creep_speed_cmps << "\n"
    << "  creep_gain_per_s: " << g.creep_gain_per_s << "\n"
    << "  arrive_radius_cm: " << g.arrive_radius_cm << "\n";
  if (!f.fll_path.empty()) o << "fll: " << f.fll_path << "\n";
  return o.str();
}

}  // namespace sb::io
