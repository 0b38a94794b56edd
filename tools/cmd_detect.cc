// Placeholder: replaced by the change that implements `soccerbench detect`.
#include "tools/commands.h"

namespace sb::tools {

void AddDetectCommand(CLI::App& /*app*/, Handler* /*run*/) {}

}  // namespace sb::tools
