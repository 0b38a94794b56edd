#include "tools/pattern_args.h"

#include <stdexcept>

#include "io/pattern_io.h"

namespace sb::tools {

void ThrowPatternError(const std::string& message) { throw io::ConfigError(message); }

void AddPatternOptions(CLI::App* app, PatternArgs* a) {
  app->add_option("--pattern", a->both,
                  "robot-top pattern YAML for both teams (config/patterns/*.yaml; default: "
                  "soccerbench's own, config/patterns/default.yaml)");
  app->add_option("--yellow-pattern", a->yellow, "pattern YAML of the yellow team");
  app->add_option("--blue-pattern", a->blue, "pattern YAML of the blue team");
}

std::array<RobotPattern, 2> ApplyPatternOptions(const PatternArgs& a,
                                                std::array<RobotPattern, 2> base) {
  if (!a.both.empty() && (!a.yellow.empty() || !a.blue.empty())) {
    throw std::invalid_argument(
        "--pattern sets both teams; not with --yellow-pattern/--blue-pattern");
  }
  if (!a.both.empty()) base[0] = base[1] = io::LoadPattern(a.both);
  if (!a.yellow.empty()) base[0] = io::LoadPattern(a.yellow);
  if (!a.blue.empty()) base[1] = io::LoadPattern(a.blue);
  return base;
}

}  // namespace sb::tools
