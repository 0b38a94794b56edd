#pragma once
// The fuzz targets' bodies, shared by the libFuzzer programs (fuzz_<target>, built
// with SB_FUZZ) and by the ordinary regression test, which runs every kept input.
// Each reads arbitrary bytes as one kind of input file. Refusals of bad input
// (io::ConfigError, std::invalid_argument) are the expected outcome; any other
// exception, a crash or a sanitizer report is a bug.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sb::fuzz {

/// One target: its name (the corpus folder) and its body.
struct Target {
  const char* name;  ///< e.g. "scenario"
  /// Reads the bytes as that input: true when accepted, false when refused as bad.
  bool (*run)(const std::uint8_t*, std::size_t);
};

/// Every target, in a fixed order.
const std::vector<Target>& Targets();

/// The target called `name`; aborts when there is none.
const Target& TargetNamed(const std::string& name);

}  // namespace sb::fuzz
