// Placeholder: replaced by the change that implements `soccerbench match`.
#include "tools/commands.h"

namespace sb::tools {

void AddMatchCommand(CLI::App& /*app*/, Handler* /*run*/) {}

}  // namespace sb::tools
