#include "common/locations.h"

#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>

namespace sb {
namespace {

namespace fs = std::filesystem;

// The running executable's folder, "" when /proc/self/exe cannot be read.
fs::path ExecutableDir() {
  char self[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return {};
  return fs::path(std::string(self, static_cast<std::size_t>(n))).parent_path();
}

// E/<relative>, lexically normal (the link is already resolved, so ".." is safe).
std::string FromExecutable(const char* relative) {
  const fs::path e = ExecutableDir();
  return e.empty() ? std::string() : (e / relative).lexically_normal().string();
}

bool Exists(const std::string& p) {
  std::error_code ec;
  return !p.empty() && fs::exists(p, ec);
}

bool IsDir(const std::string& p) {
  std::error_code ec;
  return !p.empty() && fs::is_directory(p, ec);
}

}  // namespace

std::string BesideExecutable(const std::string& name) {
  const fs::path e = ExecutableDir();
  return e.empty() ? std::string() : (e / name).string();
}

bool InstalledLayout() { return IsDir(FromExecutable(SB_DATA_DIR_FROM_BIN)); }

std::vector<std::string> HelperCandidates(const std::string& name, const std::string& build_path) {
  std::vector<std::string> out;
  const std::string helpers = FromExecutable(SB_HELPER_DIR_FROM_BIN);
  if (!helpers.empty()) out.push_back((fs::path(helpers) / name).string());
  const std::string beside = BesideExecutable(name);
  if (!beside.empty()) out.push_back(beside);
  if (!InstalledLayout() && !build_path.empty() && build_path != beside) {
    out.push_back(build_path);
  }
  return out;
}

std::vector<std::string> DataDirs() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("SOCCERBENCH_DATA_DIR"); env && *env) out.push_back(env);
  const std::string installed = FromExecutable(SB_DATA_DIR_FROM_BIN);
  if (IsDir(installed)) {
    out.push_back(installed);
  } else {
    out.push_back(SB_SOURCE_DATA_DIR);
  }
  return out;
}

std::string DataPath(const std::string& relative) {
  if (relative.empty() || fs::path(relative).is_absolute()) return "";
  for (const std::string& dir : DataDirs()) {
    const std::string p = (fs::path(dir) / relative).lexically_normal().string();
    if (Exists(p)) return p;
  }
  return "";
}

std::string InputPath(const std::string& given) {
  if (given.empty() || fs::path(given).is_absolute() || Exists(given) ||
      given.rfind("./", 0) == 0 || given.rfind("../", 0) == 0) {
    return given;
  }
  const std::string shipped = DataPath(given);
  return shipped.empty() ? given : shipped;
}

std::string ScenarioPath(const std::string& given) {
  const std::string p = InputPath(given);
  if (Exists(p)) return p;
  if (given.empty() || given.find('/') != std::string::npos) return "";
  const bool has_ext = fs::path(given).extension() == ".yaml";
  const std::string named = DataPath("scenarios/" + given + (has_ext ? "" : ".yaml"));
  return named;
}

}  // namespace sb
