// Placeholder: replaced by the change that implements `soccerbench render`.
#include "tools/commands.h"

namespace sb::tools {

void AddRenderCommand(CLI::App& /*app*/, Handler* /*run*/) {}

}  // namespace sb::tools
