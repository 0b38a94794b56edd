// Placeholder: replaced by the change that implements `soccerbench sim`.
#include "tools/commands.h"

namespace sb::tools {

void AddSimCommand(CLI::App& /*app*/, Handler* /*run*/) {}

}  // namespace sb::tools
