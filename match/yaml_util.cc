#include "match/yaml_util.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace sb::match {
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

std::string TempPathFor(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string name =
      "." + p.stem().string() + ".tmp" + std::to_string(::getpid()) + p.extension().string();
  return (p.parent_path() / name).string();
}

void CommitTemp(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw ConfigError(path + ": cannot write (rename failed)");
  }
}

void WriteFileAtomic(const std::string& path, const std::string& contents) {
  const std::string tmp = TempPathFor(path);
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw ConfigError(path + ": cannot open for writing");
    out << contents;
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw ConfigError(path + ": write failed");
    }
  }
  CommitTemp(tmp, path);
}

}  // namespace sb::match
