#pragma once
// Programs and modules that ship beside the soccerbench executable
// (soccerbench-scene, soccerbench-codec.so) are looked for in its folder.

#include <string>

namespace sb {

/// `name` in the folder of the running executable (/proc/self/exe), or "" when
/// that path cannot be read. Says nothing about whether the file exists.
std::string BesideExecutable(const std::string& name);

}  // namespace sb
