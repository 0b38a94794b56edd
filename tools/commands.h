#pragma once
// Each soccerbench subcommand lives in its own cmd_<name>.cc and registers
// itself on the CLI11 app here. A handler returns the process exit code.

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/choice.h"

namespace sb::tools {

/// What a subcommand runs once CLI11 has parsed its options; returns the exit code.
using Handler = std::function<int()>;

/// Adds an option naming one of an enum's choices (common/choice.h). The value is
/// checked against the enum's names, so a bad one is a usage error listing them, and
/// stored into *out once parsed.
template <typename E>
CLI::Option* AddChoiceOption(CLI::App* app, const std::string& name, E* out,
                             const std::string& help) {
  CLI::Option* o = app->add_option_function<std::string>(
      name, [out](const std::string& s) { *out = *TryParseChoice<E>(s); },
      help + " (" + ChoiceList<E>() + "; default " + ChoiceName(*out) + ")");
  o->check(CLI::Validator(
      [](std::string& s) -> std::string {
        return TryParseChoice<E>(s) ? "" : "'" + s + "' is not " + ChoiceList<E>();
      },
      ChoiceList<E>()));
  return o;
}

/// A validator for a number in [lo, hi] (the documented cap of an option). Unlike
/// CLI::Range it refuses NaN, and its message names the limits.
template <typename T>
CLI::Validator Within(T lo, T hi) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  const std::string text = range.str();
  return CLI::Validator(
      [lo, hi, text](std::string& s) -> std::string {
        T v{};
        if (!CLI::detail::lexical_cast(s, v) || !(v >= lo && v <= hi)) {
          return "'" + s + "' is not a number in " + text;
        }
        return "";
      },
      text);
}

/// A validator for a 64-bit seed: decimal digits only, at most 2^64 - 1. CLI11 would
/// take "-1" and "18446744073709551616" silently as 2^64 - 1.
inline CLI::Validator SeedCheck() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
          return "'" + s + "' is not a seed (an integer 0..18446744073709551615)";
        }
        return "";
      },
      "0..2^64-1");
}

/// Adds `soccerbench sim` (physics demo) to the app; sets *run when chosen.
void AddSimCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench render`.
void AddRenderCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench calibrate`.
void AddCalibrateCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench detect`.
void AddDetectCommand(CLI::App& app, Handler* run);
/// `colors`: learn colour thresholds from labelled pixels.
void AddColorsCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench match`.
void AddMatchCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench scenario`.
void AddScenarioCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench bench` and `soccerbench merge`.
void AddBenchCommands(CLI::App& app, Handler* run);
/// Adds `soccerbench ablate`.
void AddAblateCommand(CLI::App& app, Handler* run);
/// `merge --design D PATHS`: an ablation's cell files (or folders of them) into its
/// report; exit 1 when matches are missing unless `partial` (the report then says so).
/// Records of several builds are refused unless `mixed_builds` (the report lists them).
int MergeAblation(const std::string& design, const std::vector<std::string>& paths, bool json,
                  const std::string& plot, bool partial, bool mixed_builds);
/// Adds `soccerbench tune`.
void AddTuneCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench serve` and `soccerbench client` (FIRASim / VSSReferee protocol).
void AddServeCommands(CLI::App& app, Handler* run);

}  // namespace sb::tools
