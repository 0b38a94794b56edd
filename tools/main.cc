// soccerbench: the command-line front end. Each subcommand is in cmd_*.cc.

#include <exception>
#include <iostream>

#include "io/yaml_util.h"
#include "tools/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"soccerbench: a reproducible robot-soccer (VSSS 3 v 3) test bench"};
  app.set_version_flag("--version", "soccerbench " SB_VERSION);
  app.require_subcommand(1);
  sb::tools::Handler run;
  sb::tools::AddSimCommand(app, &run);
  sb::tools::AddRenderCommand(app, &run);
  sb::tools::AddCalibrateCommand(app, &run);
  sb::tools::AddDetectCommand(app, &run);
  sb::tools::AddColorsCommand(app, &run);
  sb::tools::AddMatchCommand(app, &run);
  sb::tools::AddScenarioCommand(app, &run);
  sb::tools::AddBenchCommands(app, &run);
  sb::tools::AddAblateCommand(app, &run);
  sb::tools::AddTuneCommand(app, &run);
  sb::tools::AddServeCommands(app, &run);
  // CLI11 reports an unknown first word as "A subcommand is required": name it.
  if (argc > 1 && argv[1][0] != '-') {
    try {
      app.get_subcommand(argv[1]);
    } catch (const CLI::OptionNotFound&) {
      std::cerr << "soccerbench: unknown subcommand '" << argv[1]
                << "' (soccerbench --help lists them)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print and exit 0; every usage error is one line and exits 2
    // (not CLI11's own codes 104-114).
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string where = "soccerbench";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    std::cerr << where << ": " << e.what() << " (--help lists the options)\n";
    return 2;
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
