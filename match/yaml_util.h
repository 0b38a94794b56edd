#pragma once
// Strict YAML reading shared by every config loader: unknown keys and bad
// values are errors naming the file, line and key. Also atomic file output.

#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>
#include <string>

namespace sb::match {

/// A configuration or input error; what() is "file:line: key: message".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a YAML file; throws ConfigError naming the file (and line on syntax errors).
YAML::Node LoadYamlFile(const std::string& path);

/// Parses YAML text; `name` stands for the file in messages.
YAML::Node LoadYamlString(const std::string& text, const std::string& name);

/// A YAML mapping read key by key; Finish() rejects keys nobody asked for.
class StrictMap {
 public:
  /// `file` names the source in messages; `path` is the dotted key prefix ("camera.noise").
  StrictMap(YAML::Node node, std::string file, std::string path = "");

  /// True when the key is present.
  bool Has(const std::string& key) const;

  /// Reads an optional key into *out (left unchanged when absent).
  template <typename T>
  void Get(const std::string& key, T* out) {
    used_.insert(key);
    const YAML::Node v = node_[key];
    if (!v) return;
    try {
      *out = v.as<T>();
    } catch (const YAML::Exception&) {
      Fail(v, key, "has the wrong type");
    }
  }

  /// Reads a key that must be present.
  template <typename T>
  void Require(const std::string& key, T* out) {
    if (!Has(key)) Fail(node_, key, "is missing");
    Get(key, out);
  }

  /// The nested mapping under `key` (an empty map when absent).
  StrictMap Child(const std::string& key);

  /// The raw node under `key` (marks it used).
  YAML::Node Raw(const std::string& key);

  /// Throws ConfigError for the first key that was not read.
  void Finish() const;

  /// Throws ConfigError "file:line: path.key: message" at node `at`.
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& key,
                         const std::string& message) const;

  /// The file this map came from.
  const std::string& file() const { return file_; }

 private:
  std::string Qualified(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

/// A temporary path beside `path` with the same extension (so writers that
/// pick the format from the extension still work), e.g. "dir/.frame.tmp1234.png".
std::string TempPathFor(const std::string& path);

/// Renames the finished temporary onto `path`; throws ConfigError on failure.
void CommitTemp(const std::string& tmp, const std::string& path);

/// Writes `contents` to `path` atomically (temporary file, then rename).
void WriteFileAtomic(const std::string& path, const std::string& contents);

}  // namespace sb::match
