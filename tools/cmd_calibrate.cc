// Placeholder: replaced by the change that implements `soccerbench calibrate`.
#include "tools/commands.h"

namespace sb::tools {

void AddCalibrateCommand(CLI::App& /*app*/, Handler* /*run*/) {}

}  // namespace sb::tools
