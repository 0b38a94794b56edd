#pragma once
// Each soccerbench subcommand lives in its own cmd_<name>.cc and registers
// itself on the CLI11 app here. A handler returns the process exit code.

#include <CLI/CLI.hpp>

#include <functional>

namespace sb::tools {

/// What a subcommand runs once CLI11 has parsed its options; returns the exit code.
using Handler = std::function<int()>;

/// Adds `soccerbench sim` (physics demo) to the app; sets *run when chosen.
void AddSimCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench render`.
void AddRenderCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench calibrate`.
void AddCalibrateCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench detect`.
void AddDetectCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench match`.
void AddMatchCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench scenario`.
void AddScenarioCommand(CLI::App& app, Handler* run);
/// Adds `soccerbench bench` and `soccerbench merge`.
void AddBenchCommands(CLI::App& app, Handler* run);

}  // namespace sb::tools
