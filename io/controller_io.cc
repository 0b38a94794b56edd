#include "io/controller_io.h"

#include <filesystem>
#include <sstream>

#include "common/locations.h"
#include "io/rules_io.h"
#include "io/yaml_util.h"

namespace sb::io {

namespace {

// A struct's own Validate, its message reported at the mapping's key (file:line: key: ...).
template <typename T>
void ValidateAt(StrictMap& m, const std::string& key, const T& v) {
  try {
    v.Validate();
  } catch (const std::invalid_argument& e) {
    m.Fail(m.Raw(key), key, e.what());
  }
}

}  // namespace

void ReadGains(StrictMap& m, const std::string& key, controller::MotionGains* k) {
  if (!m.Has(key)) return;
  StrictMap g = m.Child(key);
  g.Get("k_d", &k->k_d);
  g.Get("k_a", &k->k_a);
  g.Get("k_a_turn", &k->k_a_turn);
  g.Get("creep_speed_cmps", &k->creep_speed_cmps);
  g.Get("creep_gain_per_s", &k->creep_gain_per_s);
  g.Get("arrive_radius_cm", &k->arrive_radius_cm);
  g.Get("near_band_cm", &k->near_band_cm);
  g.Finish();
  ValidateAt(m, key, *k);
}

void ReadArrival(StrictMap& m, const std::string& key, controller::Arrival* a) {
  if (!m.Has(key)) return;
  StrictMap c = m.Child(key);
  c.GetChoice("rule", &a->rule);
  c.Get("radius_cm", &a->radius_cm);
  c.Get("heading_tol_deg", &a->heading_tol_deg);
  c.Finish();
  ValidateAt(m, key, *a);
}

ControllerFile LoadControllerFile(const std::string& given) {
  const std::string path = InputPath(given);  // its fll: is relative to the file read
  StrictMap m(LoadYamlFile(path), path);
  ControllerFile f;
  if (!m.Has("controller")) m.Fail(m.Raw("controller"), "controller", "is missing");
  m.GetChoice("controller", &f.kind);
  ReadGains(m, "gains", &f.settings.gains);
  ReadArrival(m, "arrival", &f.settings.arrival);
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
    << "  arrive_radius_cm: " << g.arrive_radius_cm << "\n"
    << "  near_band_cm: " << g.near_band_cm << "\n";
  const controller::Arrival& a = f.settings.arrival;
  o << "arrival:\n"
    << "  rule: " << ChoiceName(a.rule) << "\n"
    << "  radius_cm: " << a.radius_cm << "\n"
    << "  heading_tol_deg: " << a.heading_tol_deg << "\n";
  if (!f.fll_path.empty()) o << "fll: " << f.fll_path << "\n";
  return o.str();
}

}  // namespace sb::io
