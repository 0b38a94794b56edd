#include "io/rules_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/files.h"

namespace sb::io {

controller::RuleBase LoadRuleBase(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ConfigError(path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return {ss.str(), "'" + path + "'", ext == ".fis"};
}

}  // namespace sb::io
