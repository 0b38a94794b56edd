#include "io/yaml_util.h"

#include <yaml-cpp/eventhandler.h>
#include <cstdint>

#include <functional>
#include <optional>
#include <sstream>
#include <vector>

#include "common/locations.h"

namespace sb::io {

std::string At(const std::string& file, const YAML::Mark& m) {
  // yaml-cpp lines are 0-based; editors count from 1.
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1);
}

namespace {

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

// Parser events dropped, except where the last document started.
class DocumentStart : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& m) override { mark = m; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  YAML::Mark mark;  ///< start of the last document handled
};

}  // namespace

YAML::Node LoadYamlFile(const std::string& path) {
  const std::string file = InputPath(path);  // or the installed copy (common/locations.h)
  return LoadYamlString(ReadInputFile(file, kMaxYamlBytes), file);
}

YAML::Node LoadYamlString(const std::string& text, const std::string& name) {
  YAML::Node root;
  std::optional<YAML::Mark> second;
  try {
    root = YAML::Load(text);
    // yaml-cpp 0.7's LoadAll loops for ever on some malformed input (found by
    // fuzzing): look for a second document with at most two bounded steps instead.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStart start;
    if (parser.HandleNextDocument(start) && parser.HandleNextDocument(start)) second = start.mark;
  } catch (const YAML::ParserException& e) {
    throw ConfigError(At(name, e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw ConfigError(name + ": empty document");
  if (second) {
    throw ConfigError(At(name, *second) +
                      ": a second YAML document (a file holds one; remove the '---')");
  }
  CheckTree(root, name);
  return root;
}

StrictMap::StrictMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(At(file_, node_.Mark()) + ": " + (path_.empty() ? "document" : path_) +
                      ": expected a mapping");
  }
}

namespace {
thread_local StrictMapKeyLog* key_log = nullptr;  // the innermost live one
}  // namespace

StrictMapKeyLog::StrictMapKeyLog() : outer_(key_log) { key_log = this; }

StrictMapKeyLog::~StrictMapKeyLog() { key_log = outer_; }

void StrictMap::Note(const std::string& key) const {
  if (key_log) key_log->keys_.insert(Qualified(key));
}

bool StrictMap::Has(const std::string& key) const {
  Note(key);  // every other lookup but Get goes through here
  return node_ && node_.IsMap() && node_[key];
}

std::vector<std::string> StrictMap::Keys() const {
  std::vector<std::string> out;
  if (!node_ || !node_.IsMap()) return out;
  for (const auto& kv : node_) {
    std::string k;
    try {
      k = kv.first.as<std::string>();
    } catch (const YAML::Exception&) {
      Fail(kv.first, "?", "a key must be a string");
    }
    out.push_back(k);
  }
  return out;
}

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
