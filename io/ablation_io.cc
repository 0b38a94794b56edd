#include "io/ablation_io.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "common/hash.h"
#include "common/locations.h"
#include "controller/fuzzy_shape.h"
#include "controller/motion.h"
#include "io/controller_io.h"
#include "io/scenario_io.h"

namespace sb::io {
namespace {

using match::ControllerKind;

// A team of the design: a controller kind, or a controller file (gains, arrival, rules).
struct TeamSpec {
  ControllerKind kind = ControllerKind::kFuzzy;
  std::optional<match::ControllerSettings> settings;  // from a file; unset: the config's
  std::string label;
};

TeamSpec ReadTeam(StrictMap& m, const std::string& key, ControllerKind dflt,
                  const std::filesystem::path& dir) {
  TeamSpec t;
  t.kind = dflt;
  t.label = ChoiceName(dflt);
  if (!m.Has(key)) return t;
  StrictMap c = m.Child(key);
  const bool has_kind = c.Has("controller"), has_file = c.Has("file");
  c.GetChoice("controller", &t.kind);
  std::string file;
  c.Get("file", &file);
  c.Finish();
  if (has_kind == has_file) {
    m.Fail(m.Raw(key), key, "give exactly one of controller: (fuzzy | proportional) and file:");
  }
  if (has_file) {
    std::filesystem::path p(file);
    if (p.is_relative()) p = dir / p;
    const ControllerFile f = LoadControllerFile(p.string());
    t.kind = f.kind;
    t.settings = f.settings;
    t.label = file;
  } else {
    t.label = ChoiceName(t.kind);
  }
  return t;
}

std::string Label(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << v;
  return e.c_str();
}

// Writes `value` at the dotted `path` of the mapping `root` (creating mappings).
void SetPath(YAML::Node root, const std::string& path, const YAML::Node& value) {
  YAML::Node cur;
  cur.reset(root);
  std::size_t from = 0;
  for (;;) {
    const std::size_t dot = path.find('.', from);
    const std::string part = path.substr(from, dot == std::string::npos ? dot : dot - from);
    if (dot == std::string::npos) {
      cur[part] = value;
      return;
    }
    if (!cur[part] || !cur[part].IsMap()) cur[part] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next;
    next.reset(cur[part]);
    cur.reset(next);
    from = dot + 1;
  }
}

// The value of a test-team level, or a refusal naming the design's line.
template <typename T>
T LevelAs(const StrictMap& m, const AblationFactor& f, std::size_t k, const char* what) {
  try {
    return f.values[k].as<T>();
  } catch (const YAML::Exception&) {
    m.Fail(f.values[k], "factors." + f.name, "level '" + f.labels[k] + "' is not " + what);
  }
}

double LevelNumber(const StrictMap& m, const AblationFactor& f, std::size_t k, double lo,
                   double hi) {
  const double v = LevelAs<double>(m, f, k, "a number");
  if (!(std::isfinite(v) && v >= lo && v <= hi)) {
    std::ostringstream s;
    s << "level '" << f.labels[k] << "' must be in [" << lo << ", " << hi << "]";
    m.Fail(f.values[k], "factors." + f.name, s.str());
  }
  return v;
}

template <typename E>
E LevelChoice(const StrictMap& m, const AblationFactor& f, std::size_t k) {
  const std::optional<E> v = TryParseChoice<E>(f.labels[k]);
  if (!v) {
    m.Fail(f.values[k], "factors." + f.name,
           "level '" + f.labels[k] + "' is not " + ChoiceList<E>());
  }
  return *v;
}

// Checks every level of a test-team factor once, at load (before any cell is built).
void CheckLevels(const StrictMap& m, const AblationFactor& f) {
  for (std::size_t k = 0; k < f.values.size(); ++k) {
    switch (f.kind) {
      case FactorKind::kMotion:
        LevelChoice<ControllerKind>(m, f, k);
        break;
      case FactorKind::kArrivalRule:
        LevelChoice<controller::ArrivalRule>(m, f, k);
        break;
      case FactorKind::kArrivalCm:
        LevelNumber(m, f, k, 0.01, 50.0);
        break;
      case FactorKind::kHeadingTolDeg:
        LevelNumber(m, f, k, 0.0, 89.0);
        break;
      case FactorKind::kFuzzyNearBand:
        LevelNumber(m, f, k, 0.0, 50.0);
        break;
      case FactorKind::kFuzzyBackward:
        LevelAs<bool>(m, f, k, "true or false");
        break;
      case FactorKind::kConfig:
        break;
    }
  }
}

}  // namespace

std::string CellLabel(const AblationDesign& d, const AblationCell& c) {
  std::string s;
  for (std::size_t i = 0; i < d.factors.size(); ++i) {
    if (!s.empty()) s += " ";
    s += d.factors[i].name + "=" + d.factors[i].labels[static_cast<std::size_t>(c.levels[i])];
  }
  return s;
}

AblationDesign LoadAblationDesign(const std::string& given, const AblationOverrides& over) {
  const std::string path = InputPath(given);  // its config: is relative to the file read
  const std::string bytes = ReadInputFile(path, kMaxYamlBytes);
  const YAML::Node root = LoadYamlString(bytes, path);
  StrictMap m(root, path);
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  AblationDesign d;
  d.file = path;
  Fnv1a h;
  h.Add(bytes);
  d.content_hash = h.value();
  m.Get("description", &d.description);
  m.Get("matches", &d.matches);
  if (!(d.matches >= 2 && d.matches <= 1000000)) {
    m.Fail(m.Raw("matches"), "matches", "must be in [2, 1000000] (pairs of side-swapped matches)");
  }
  m.Get("seed", &d.seed);
  // The base match: the config file (if any) with the design's duration and mode over it.
  YAML::Node base(YAML::NodeType::Map);
  std::string config_name = path;
  if (m.Has("config")) {
    std::string config;
    m.Get("config", &config);
    std::filesystem::path p(config);
    if (p.is_relative()) p = dir / p;
    config_name = p.string();
    base = LoadYamlFile(config_name);
    if (!base.IsMap()) m.Fail(m.Raw("config"), "config", config_name + " is not a mapping");
    if (base["seed"]) {
      if (!m.Has("seed")) d.seed = base["seed"].as<std::uint64_t>();  // the design's own wins
      base.remove("seed");
    }
  }
  if (m.Has("duration_s")) base["duration_s"] = m.Raw("duration_s");
  if (m.Has("mode")) base["mode"] = m.Raw("mode");
  const TeamSpec test = ReadTeam(m, "test", ControllerKind::kFuzzy, dir);
  const TeamSpec ref = ReadTeam(m, "reference", ControllerKind::kProportional, dir);
  d.test_label = test.label;
  d.reference_label = ref.label;

  // Factors, in file order.
  const YAML::Node fnode = m.Raw("factors");
  if (!fnode || !fnode.IsMap() || fnode.size() == 0) {
    m.Fail(fnode ? fnode : root, "factors", "expected a mapping of factor: [levels]");
  }
  for (const auto& kv : fnode) {
    AblationFactor f;
    f.name = kv.first.as<std::string>();
    const std::optional<FactorKind> kind = TryParseChoice<FactorKind>(f.name);
    f.kind = kind ? *kind : FactorKind::kConfig;
    if (f.kind == FactorKind::kConfig &&
        (f.name == "seed" || f.name.rfind("controllers", 0) == 0 || f.name == "duration_s")) {
      m.Fail(kv.first, "factors." + f.name,
             "cannot be a factor (the seeds are common to every cell; the controllers are "
             "test:/reference: and the motion factor; duration is the design's)");
    }
    if (!kv.second.IsSequence() || kv.second.size() < 2 || kv.second.size() > 4) {
      m.Fail(kv.second, "factors." + f.name, "expected a list of 2 to 4 levels");
    }
    std::set<std::string> seen;
    for (const auto& v : kv.second) {
      const std::string l = Label(v);
      if (!seen.insert(l).second) m.Fail(v, "factors." + f.name, "level '" + l + "' repeats");
      f.labels.push_back(l);
      f.values.push_back(v);
    }
    CheckLevels(m, f);
    if (f.kind == FactorKind::kConfig && f.name == "mode" && over.mode) {
      m.Fail(kv.first, "factors.mode", "is a factor of the design: --mode does not apply");
    }
    for (const AblationFactor& g : d.factors) {
      if (g.name == f.name) m.Fail(kv.first, "factors." + f.name, "repeats");
    }
    d.factors.push_back(f);
  }

  // Cells: every combination, or the listed ones ({factor: level, ...}, each naming all).
  std::vector<std::vector<int>> combos;
  if (m.Has("cells")) {
    d.full_factorial = false;
    const YAML::Node cn = m.Raw("cells");
    if (!cn.IsSequence() || cn.size() < 2)
      m.Fail(cn, "cells", "expected a list of 2 or more cells");
    std::set<std::vector<int>> seen;
    for (const auto& c : cn) {
      if (!c.IsMap()) m.Fail(c, "cells", "expected {factor: level, ...}");
      std::vector<int> lv(d.factors.size(), -1);
      for (const auto& kv : c) {
        const std::string fname = kv.first.as<std::string>();
        std::size_t i = 0;
        while (i < d.factors.size() && d.factors[i].name != fname) ++i;
        if (i == d.factors.size()) m.Fail(kv.first, "cells", "'" + fname + "' is not a factor");
        const std::string l = Label(kv.second);
        const auto& labels = d.factors[i].labels;
        std::size_t k = 0;
        while (k < labels.size() && labels[k] != l) ++k;
        if (k == labels.size()) {
          m.Fail(kv.second, "cells", "'" + l + "' is not a level of " + fname);
        }
        lv[i] = static_cast<int>(k);
      }
      for (std::size_t i = 0; i < lv.size(); ++i) {
        if (lv[i] < 0) m.Fail(c, "cells", "a cell must name a level of " + d.factors[i].name);
      }
      if (!seen.insert(lv).second) m.Fail(c, "cells", "duplicate cell");
      combos.push_back(lv);
    }
  } else {
    // Mixed radix, the last factor fastest.
    std::size_t total = 1;
    for (const AblationFactor& f : d.factors) total *= f.labels.size();
    if (total > 256) m.Fail(fnode, "factors", "more than 256 cells: list them in cells:");
    for (std::size_t n = 0; n < total; ++n) {
      std::vector<int> lv(d.factors.size(), 0);
      std::size_t rest = n;
      for (std::size_t i = d.factors.size(); i-- > 0;) {
        lv[i] = static_cast<int>(rest % d.factors[i].labels.size());
        rest /= d.factors[i].labels.size();
      }
      combos.push_back(lv);
    }
  }
  m.Finish();
  if (over.matches) d.matches = *over.matches;
  if (over.seed) d.seed = *over.seed;

  match::MatchOptions defaults;
  defaults.mode = match::Mode::kTruth;  // as bench: truth unless the design says vision
  // Each config level alone first, so a bad path or value names the factor's line.
  for (const AblationFactor& f : d.factors) {
    if (f.kind != FactorKind::kConfig) continue;
    for (std::size_t k = 0; k < f.values.size(); ++k) {
      YAML::Node node = YAML::Clone(base);
      SetPath(node, f.name, f.values[k]);
      try {
        ParseMatchConfigNode(node, config_name, defaults);
      } catch (const ConfigError& e) {
        m.Fail(f.values[k], "factors." + f.name,
               "level '" + f.labels[k] + "' is refused by the match config: " + e.what());
      }
    }
  }
  for (const std::vector<int>& lv : combos) {
    AblationCell cell;
    cell.levels = lv;
    YAML::Node node = YAML::Clone(base);
    for (std::size_t i = 0; i < d.factors.size(); ++i) {
      const AblationFactor& f = d.factors[i];
      if (f.kind == FactorKind::kConfig)
        SetPath(node, f.name, f.values[static_cast<std::size_t>(lv[i])]);
    }
    match::MatchOptions o;
    try {
      o = ParseMatchConfigNode(node, config_name, defaults);
    } catch (const ConfigError& e) {
      // The config's reader names the key; say which cell of the design made it.
      throw ConfigError(path + ": cell " + CellLabel(d, cell) + ": " + e.what());
    }
    if (over.duration_s) o.duration_s = *over.duration_s;
    if (over.mode) o.mode = *over.mode;
    o.yellow_controller = test.kind;
    if (test.settings) o.settings[0] = *test.settings;
    o.blue_controller = ref.kind;
    if (ref.settings) o.settings[1] = *ref.settings;
    match::ControllerSettings& ts = o.settings[0];
    // Test-team factors; a level that does not apply to the cell's law is refused.
    bool backward_off = false;
    for (std::size_t i = 0; i < d.factors.size(); ++i) {
      const AblationFactor& f = d.factors[i];
      const auto k = static_cast<std::size_t>(lv[i]);
      switch (f.kind) {
        case FactorKind::kMotion:
          o.yellow_controller = LevelChoice<ControllerKind>(m, f, k);
          break;
        case FactorKind::kArrivalCm:
          ts.arrival.radius_cm = LevelNumber(m, f, k, 0.01, 50.0);
          break;
        case FactorKind::kHeadingTolDeg:
          ts.arrival.heading_tol_deg = LevelNumber(m, f, k, 0.0, 89.0);
          break;
        case FactorKind::kArrivalRule:
          ts.arrival.rule = LevelChoice<controller::ArrivalRule>(m, f, k);
          break;
        case FactorKind::kFuzzyNearBand:
          ts.gains.near_band_cm = LevelNumber(m, f, k, 0.0, 50.0);
          break;
        case FactorKind::kFuzzyBackward:
          backward_off = !LevelAs<bool>(m, f, k, "true or false");
          break;
        case FactorKind::kConfig:
          break;
      }
    }
    for (std::size_t i = 0; i < d.factors.size(); ++i) {
      const AblationFactor& f = d.factors[i];
      const bool fuzzy_only =
          f.kind == FactorKind::kFuzzyBackward || f.kind == FactorKind::kFuzzyNearBand;
      if (fuzzy_only && o.yellow_controller != ControllerKind::kFuzzy) {
        m.Fail(fnode[f.name], "factors." + f.name,
               "does not apply to cell " + CellLabel(d, cell) + ": its motion law is " +
                   ChoiceName(o.yellow_controller) + " (fuzzy only)");
      }
      const bool task_only = f.kind == FactorKind::kArrivalCm ||
                             f.kind == FactorKind::kHeadingTolDeg ||
                             f.kind == FactorKind::kFuzzyNearBand;
      if (task_only && ts.arrival.rule != controller::ArrivalRule::kTask) {
        m.Fail(fnode[f.name], "factors." + f.name,
               "does not apply to cell " + CellLabel(d, cell) +
                   ": its arrival rule is the controller's own");
      }
    }
    if (backward_off) {
      const std::string text = ts.rules ? ts.rules->text : controller::EmbeddedFll();
      if (ts.rules && ts.rules->fis) {
        m.Fail(fnode["fuzzy_backward"], "factors.fuzzy_backward",
               "needs a FuzzyLite Language rule base, not a .fis file");
      }
      try {
        ts.rules = controller::RuleBase{controller::WithoutBackwardRules(text),
                                        "'fuzzy_shoot.fll without backward rules'", false};
      } catch (const std::invalid_argument& e) {
        m.Fail(fnode["fuzzy_backward"], "factors.fuzzy_backward", e.what());
      }
    }
    try {
      match::Validate(o);
      for (int t = 0; t < 2; ++t) {
        const match::ControllerSettings& s = o.settings[static_cast<std::size_t>(t)];
        controller::MakeMotionController(t == 0 ? o.yellow_controller : o.blue_controller,
                                         controller::MotionLimits{}, s.rules ? &*s.rules : nullptr,
                                         s.gains, s.arrival);
      }
    } catch (const std::invalid_argument& e) {
      throw ConfigError(path + ": cell " + CellLabel(d, cell) + ": " + e.what());
    }
    cell.options = o;
    d.cells.push_back(std::move(cell));
  }
  return d;
}

}  // namespace sb::io
