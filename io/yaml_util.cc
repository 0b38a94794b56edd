#include "io/yaml_util.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace sb::io {
namespace {

std::string At(const std::string& file, const YAML::Mark& m) {
  // yaml-cpp lines are 0-based; editors count from 1.
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1);
}

// Rejects duplicate keys (yaml-cpp keeps both and reads the first) and bounds
// the nodes a reader may visit: an alias is one node in memory but is walked
// again at every reference, so a "billion laughs" file would never finish.
void CheckTree(const YAML::Node& root, const std::string& name) {
  std::int64_t visited = 0;
  std::function<void(const YAML::Node&)> walk = [&](const YAML::Node& n) {
    if (++visited > kMaxYamlNodes) {
      throw ConfigError(At(name, n.Mark()) + ": more than " + std::to_string(kMaxYamlNodes) +
                        " YAML nodes (aliases expanding?)");
    }
    if (n.IsSequence()) {
      for (const auto& e : n) walk(e);
    } else if (n.IsMap()) {
      std::vector<std::string> keys;
      for (const auto& kv : n) {
        if (kv.first.IsScalar()) {
          const std::string k = kv.first.Scalar();
          for (const std::string& prev : keys) {
            if (prev == k)
              throw ConfigError(At(name, kv.first.Mark()) + ": " + k + ": duplicate key");
          }
          keys.push_back(k);
        }
        walk(kv.first);
        walk(kv.second);
      }
    }
  };
  walk(root);
}

}  // namespace

YAML::Node LoadYamlFile(const std::string& path) {
  return LoadYamlString(ReadInputFile(path, kMaxYamlBytes), path);
}

YAML::Node LoadYamlString(const std::string& text, const std::string& name) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(At(name, e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (docs.empty() || docs[0].IsNull()) throw ConfigError(name + ": empty document");
  if (docs.size() > 1) {
    throw ConfigError(At(name, docs[1].Mark()) +
                      ": a second YAML document (a file holds one; remove the '---')");
  }
  CheckTree(docs[0], name);
  return docs[0];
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
    if (!kv.first.IsScalar()) Fail(kv.first, "?", "a key must be a plain name");
    const std::string k = kv.first.Scalar();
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
