// Placeholder: replaced by the change that implements `soccerbench bench` and `merge`.
#include "tools/commands.h"

namespace sb::tools {

void AddBenchCommands(CLI::App& /*app*/, Handler* /*run*/) {}

}  // namespace sb::tools
