// Placeholder: replaced by the change that implements `soccerbench scenario`.
#include "tools/commands.h"

namespace sb::tools {

void AddScenarioCommand(CLI::App& /*app*/, Handler* /*run*/) {}

}  // namespace sb::tools
