// libFuzzer entry point of one target (SB_FUZZ_TARGET, set per program).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sb::fuzz::Target& target = sb::fuzz::TargetNamed(SB_FUZZ_TARGET);
  target.run(data, size);
  return 0;
}
