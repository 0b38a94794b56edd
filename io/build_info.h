#pragma once
// The build and the CPU a record was made with (its run's "build" and "cpu"), so records
// of two builds are not merged or resumed together unknowingly (bench/bench.h), and a
// difference between two machines' records can be traced to what differs.

#include <nlohmann/json.hpp>

namespace sb::io {

/// {"commit", "dirty", "compiler", "flags", "libraries": {...}}: the git commit of the
/// source ("unknown" outside its checkout; dirty null then), whether tracked files
/// differed from it, the compiler and its code-generation flags, and the library
/// versions compiled against. Constant for one binary.
nlohmann::ordered_json BuildJson();

/// {"arch", "model", "features": {"sse4.2", "avx", "avx2", "avx512f", "fma": bool}}: the
/// CPU this process runs on ("model" null where /proc/cpuinfo does not name it).
nlohmann::ordered_json CpuJson();

}  // namespace sb::io
