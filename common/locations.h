#pragma once
// Where soccerbench finds what ships with it: its helpers (the soccerbench-scene
// program, the soccerbench-codec.so module) and its data (config/, scenarios/).
// Every such lookup goes through here. E is the running executable's folder
// (/proc/self/exe); an installed layout is one where E/../share/soccerbench is a
// folder (cmake --install, the .deb).
//
// Helper NAME, first that qualifies:
//   1. the variable naming it (SOCCERBENCH_SCENE_HELPER, SOCCERBENCH_CODEC_MODULE;
//      checked by the caller, which refuses a wrong value rather than looking on)
//   2. E/../libexec/soccerbench/NAME   (installed)
//   3. E/NAME                          (copied beside the executable)
//   4. the build's own copy            (build tree only: never for an installed layout)
// Data folders, searched in this order:
//   1. $SOCCERBENCH_DATA_DIR
//   2. E/../share/soccerbench          (installed)
//   3. the source tree of the build    (build tree only: never for an installed layout)
// The relative parts of 2 come from the install rules (GNUInstallDirs), so a prefix
// can be moved as a whole.

#include <string>
#include <vector>

namespace sb {

/// `name` in the folder of the running executable, or "" when /proc/self/exe
/// cannot be read. Says nothing about whether the file exists.
std::string BesideExecutable(const std::string& name);

/// True when the running executable sits in an installed layout (see above).
bool InstalledLayout();

/// Places 2-4 above for helper `name`, in order, without the ones that do not
/// apply (no executable path, installed layout); `build_path` is the build's copy.
std::vector<std::string> HelperCandidates(const std::string& name, const std::string& build_path);

/// The data folders above, in order (those that apply; none need exist).
std::vector<std::string> DataDirs();

/// `relative` (e.g. "config/patterns/default.yaml") in the first data folder that
/// holds it, or "" when none does.
std::string DataPath(const std::string& relative);

/// An input file the user named: as given when it exists, is absolute or starts
/// with ./ or ../ (the working directory, explicitly); else the data folders'
/// copy (DataPath) when there is one; else as given, so the error names it.
std::string InputPath(const std::string& given);

/// A scenario the user named: InputPath, and when that is not a file and the name
/// has no '/', the installed scenario of that name: "kickoff" or "kickoff.yaml" is
/// scenarios/kickoff.yaml in the data folders. "" when none of these exists.
std::string ScenarioPath(const std::string& given);

}  // namespace sb
