#pragma once
// Controller files: a motion controller's kind, gains and (fuzzy) rule base, as
// `tune` writes them and `match --home-config` / `bench --home-config` read them:
//
//   controller: fuzzy
//   gains: {k_d: 0.85, k_a: 0.12, k_a_turn: 0.2}   # paper units; absent keys: the paper's
//   arrival: {radius_cm: 1.7, heading_tol_deg: 0}  # the task's arrival (absent: the default)
//   fll: fuzzy-tuned.fll                            # optional, relative to this file

#include <string>

#include "io/yaml_util.h"
#include "match/options.h"

namespace sb::io {

/// The contents of a controller file.
struct ControllerFile {
  match::ControllerKind kind = match::ControllerKind::kFuzzy;  ///< which controller
  match::ControllerSettings settings;                          ///< gains, rule base
  std::string fll_path;  ///< the rule base's file as written in it ("" = the shipped one)
};

/// Reads a `gains:` mapping (paper units) into *g over its values; validates it.
void ReadGains(StrictMap& m, const std::string& key, controller::MotionGains* g);

/// Reads an `arrival:` mapping (rule, radius_cm, heading_tol_deg) into *a; validates it.
void ReadArrival(StrictMap& m, const std::string& key, controller::Arrival* a);

/// Reads a controller file (and its rule base); throws ConfigError "file:line: key: ...".
ControllerFile LoadControllerFile(const std::string& path);

/// The YAML text of a controller file; `fll_path` is written as given.
std::string ControllerFileYaml(const ControllerFile& f, const std::string& comment = "");

}  // namespace sb::io
