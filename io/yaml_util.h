#pragma once
// Strict YAML reading shared by every config loader: unknown keys and bad
// values are errors naming the file, line and key.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/choice.h"
#include "io/files.h"

namespace sb::io {

/// The largest YAML file any loader reads (16 MiB; the shipped ones are a few kB).
inline constexpr std::size_t kMaxYamlBytes = std::size_t{16} << 20;
/// The most nodes a YAML document may have, counting each alias use again.
inline constexpr std::int64_t kMaxYamlNodes = 1'000'000;

/// Parses a YAML file holding one non-empty document without duplicate keys; throws
/// ConfigError naming the file (and line on syntax errors). A relative path missing
/// from the working directory is read from the data folders (sb::InputPath).
YAML::Node LoadYamlFile(const std::string& path);

/// Parses YAML text like LoadYamlFile; `name` stands for the file in messages.
YAML::Node LoadYamlString(const std::string& text, const std::string& name);

/// "file:line" of a YAML position ("file" when it has none).
std::string At(const std::string& file, const YAML::Mark& m);

/// While one lives, the dotted path ("faults.light_step.gain") of every key a StrictMap on
/// this thread asks for, present or not, is noted: a test can check that a sample file names
/// every key a loader reads, and no other.
class StrictMapKeyLog {
 public:
  StrictMapKeyLog();
  ~StrictMapKeyLog();
  StrictMapKeyLog(const StrictMapKeyLog&) = delete;
  StrictMapKeyLog& operator=(const StrictMapKeyLog&) = delete;

  /// The keys asked for so far.
  const std::set<std::string>& keys() const { return keys_; }

 private:
  friend class StrictMap;
  std::set<std::string> keys_;
  StrictMapKeyLog* outer_;
};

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
    Note(key);
    used_.insert(key);
    const YAML::Node v = node_[key];
    if (!v) return;
    try {
      *out = v.as<T>();
    } catch (const YAML::Exception&) {
      Fail(v, key, "has the wrong type");
    }
  }

  /// Reads an optional named choice (an enum with a ChoiceTable) into *out.
  template <typename E>
  void GetChoice(const std::string& key, E* out) {
    if (!Has(key)) {
      used_.insert(key);
      return;
    }
    std::string text;
    Get(key, &text);
    const std::optional<E> v = TryParseChoice<E>(text);
    if (!v) Fail(node_[key], key, "'" + text + "' is not " + ChoiceList<E>());
    *out = *v;
  }

  /// Reads a key that must be present.
  template <typename T>
  void Require(const std::string& key, T* out) {
    if (!Has(key)) Fail(node_, key, "is missing");
    Get(key, out);
  }

  /// Every key, in file order.
  std::vector<std::string> Keys() const;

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
  void Note(const std::string& key) const;  // to the StrictMapKeyLog, if any

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace sb::io
