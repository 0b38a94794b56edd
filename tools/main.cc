// soccerbench: the command-line front end. Each subcommand is in cmd_*.cc.

#include <exception>
#include <iostream>

#include "io/yaml_util.h"
#include "tools/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"soccerbench: a reproducible robot-soccer (VSSS 3 v 3) test bench"};
  app.require_subcommand(1);
  sb::tools::Handler run;
  sb::tools::AddSimCommand(app, &run);
  sb::tools::AddRenderCommand(app, &run);
  sb::tools::AddCalibrateCommand(app, &run);
  sb::tools::AddDetectCommand(app, &run);
  sb::tools::AddMatchCommand(app, &run);
  sb::tools::AddScenarioCommand(app, &run);
  sb::tools::AddBenchCommands(app, &run);
  sb::tools::AddTuneCommand(app, &run);
  sb::tools::AddServeCommands(app, &run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 2 (not CLI11's own codes).
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    return run ? run() : 0;
  } catch (const sb::io::ConfigError& e) {
    std::cerr << "soccerbench: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "soccerbench: invalid input: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "soccerbench: error: " << e.what() << "\n";
    return 1;
  }
}
