// hil/sim/yaml_fields.hpp — strict YAML documents and checked reads of their fields that fail with
// a ConfigError naming the file, line, column and field path (internal to the world model's
// loaders). SPDX-License-Identifier: Apache-2.0
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <utility>

#include "hil/sim/config_error.hpp"

namespace hil::sim {

/// Length of the valid UTF-8 sequence at text[i] (1..4), or 0 if the bytes there are not one
/// (overlong forms, surrogates and code points above U+10FFFF are invalid too).
std::size_t utf8SequenceLength(const std::string& text, std::size_t i);

/// Reads fields of one YAML file. Every failure throws ConfigError; the public loaders catch it.
///
/// Strictness: loadDocument() refuses a file that is not text (NUL bytes, invalid UTF-8) and any
/// mapping that repeats a key; every field read (has(), required() and the reads built on them)
/// is remembered per mapping, and requireAllKeysRead() then refuses every key the loader never
/// asked for, with a did-you-mean among the keys it did ask for in that mapping.
class YamlFields {
 public:
  /// Largest file loadDocument() reads.
  static constexpr std::size_t kMaxFileBytes = 4U << 20U;

  explicit YamlFields(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  /// Parses `*text`, or the file when text is null: a readable file (not a directory) of at
  /// most kMaxFileBytes, valid UTF-8 without NUL bytes, YAML syntax, no mapping with a repeated
  /// or non-scalar key.
  YAML::Node loadDocument(const std::string* text) const;
  /// Refuses the first key (in document order) of a mapping the loader read from that it never
  /// asked for: "unknown field; did you mean 'x'? (expected a, b, c)".
  void requireAllKeysRead(const YAML::Node& root) const;
  /// The closest of `candidates` to `key` when it is close enough to be a misspelling, else "".
  static std::string closest(const std::string& key, const std::set<std::string>& candidates);

  /// Throws ConfigError at the node's mark (or at `fallback`'s if the node has none).
  [[noreturn]] void fail(const YAML::Node& at, const std::string& field,
                         const std::string& problem) const;
  [[noreturn]] void fail(const YAML::Node& at, const YAML::Node& fallback, const std::string& field,
                         const std::string& problem) const;

  /// "path.key", or "key" when path is empty.
  static std::string join(const std::string& path, const std::string& key);
  /// "path[index]".
  static std::string index(const std::string& path, std::size_t index);

  /// The node must be a mapping.
  void requireMap(const YAML::Node& node, const std::string& path) const;
  /// The node must be a sequence.
  void requireSequence(const YAML::Node& node, const std::string& path) const;
  /// map[key], which must exist.
  YAML::Node required(const YAML::Node& map, const std::string& path, const char* key) const;
  bool has(const YAML::Node& map, const char* key) const;

  /// A number in [min, max].
  double number(const YAML::Node& map, const std::string& path, const char* key, double min,
                double max) const;
  /// A number in [min, max], or fallback when the key is absent.
  double numberOr(const YAML::Node& map, const std::string& path, const char* key, double fallback,
                  double min, double max) const;
  /// An integer in [min, max].
  long long integer(const YAML::Node& map, const std::string& path, const char* key, long long min,
                    long long max) const;
  long long integerOr(const YAML::Node& map, const std::string& path, const char* key,
                      long long fallback, long long min, long long max) const;
  /// A non-empty string.
  std::string text(const YAML::Node& map, const std::string& path, const char* key) const;
  std::string textOr(const YAML::Node& map, const std::string& path, const char* key,
                     const std::string& fallback) const;
  bool flagOr(const YAML::Node& map, const std::string& path, const char* key, bool fallback) const;
  /// A documented parameter: a mapping {value: number, source: "why"} with a non-empty source.
  double parameter(const YAML::Node& map, const std::string& path, const char* key, double min,
                   double max) const;

  /// A scalar node as a number in [min, max] (for sequence items).
  double scalarNumber(const YAML::Node& node, const YAML::Node& parent, const std::string& field,
                      double min, double max) const;

 private:
  void consult(const YAML::Node& map, const char* key) const;
  void checkKeys(const YAML::Node& node, const std::string& path) const;

  std::string file_;
  /// Keys asked for, by the position of their mapping in the document.
  mutable std::map<int, std::set<std::string>> consulted_;
};

}  // namespace hil::sim
