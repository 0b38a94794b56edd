#include "io/yaml_util.h"

#include <fstream>

namespace sb::io {
namespace {

std::string At(const std::string& file, const YAML::Mark& m) {
  // yaml-cpp lines are 0-based; editors count from 1.
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1);
}

}  // namespace

YAML::Node LoadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  try {
    return YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(At(path, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

YAML::Node LoadYamlString(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(At(name, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

StrictMap::StrictMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(At(file_, node_.Mark()) + ": " + (path_.empty() ? "document" : path_) +
                      ": expected a mapping");
  }
}

bool StrictMap::Has(const std::string& key) const { return node_ && node_.IsMap() && node_[key]; }

StrictMap StrictMap::Child(const std::string& key) {
  used_.insert(key);
  const YAML::Node v = Has(key) ? node_[key] : YAML::Node(YAML::NodeType::Map);
  return StrictMap(v, file_, Qualified(key));
}

YAML::Node StrictMap::Raw(const std::string& key) {
  used_.insert(key);
  return Has(key) ? node_[key] : YAML::Node();
}

void StrictMap::Finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (!used_.count(k)) Fail(kv.first, k, "unknown key");
  }
}

void StrictMap::Fail(const YAML::Node& at, const std::string& key,
                     const std::string& message) const {
  throw ConfigError(At(file_, at.Mark()) + ": " + Qualified(key) + ": " + message);
}

std::string StrictMap::Qualified(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

}  // namespace sb::io
