// hil/sim/yaml_fields.cpp — checked YAML field reads with file/line/field errors.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sim/yaml_fields.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace hil::sim {

ConfigError::ConfigError(std::string file, int line, int column, std::string field,
                         std::string problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         field + ": " + problem),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

namespace {

// yaml-cpp marks are 0-based; a node without a place (a missing key) has line -1.
bool hasMark(const YAML::Node& node) { return node.IsDefined() && node.Mark().line >= 0; }

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Optimal-string-alignment distance (a swap of two neighbours counts one edit).
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) {
    d[i][0] = i;
  }
  for (std::size_t j = 0; j <= b.size(); ++j) {
    d[0][j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0U : 1U;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

std::string lowered(std::string text) {
  for (char& c : text) {
    if (c >= 'A' && c <= 'Z') {
      c = static_cast<char>(c - 'A' + 'a');
    }
  }
  return text;
}

// The 1-based line and column (in characters) of byte `offset` of `text`.
std::pair<int, int> placeOf(const std::string& text, std::size_t offset) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte == '\n') {
      ++line;
      column = 1;
    } else if ((byte & 0xC0U) != 0x80U) {  // not a continuation byte
      ++column;
    }
  }
  return {line, column};
}

std::string hexByte(unsigned char byte) {
  static const char* const kDigits = "0123456789ABCDEF";
  return std::string("0x") + kDigits[byte >> 4U] + kDigits[byte & 0xFU];
}

}  // namespace

std::size_t utf8SequenceLength(const std::string& text, std::size_t i) {
  const auto at = [&](std::size_t k) {
    return k < text.size() ? static_cast<unsigned char>(text[k]) : 0U;
  };
  const unsigned lead = at(i);
  if (lead < 0x80U) {
    return 1;
  }
  std::size_t length = 0;
  unsigned low = 0x80U;
  unsigned high = 0xBFU;
  if (lead >= 0xC2U && lead <= 0xDFU) {
    length = 2;
  } else if (lead >= 0xE0U && lead <= 0xEFU) {
    length = 3;
    low = lead == 0xE0U ? 0xA0U : 0x80U;
    high = lead == 0xEDU ? 0x9FU : 0xBFU;
  } else if (lead >= 0xF0U && lead <= 0xF4U) {
    length = 4;
    low = lead == 0xF0U ? 0x90U : 0x80U;
    high = lead == 0xF4U ? 0x8FU : 0xBFU;
  } else {
    return 0;
  }
  for (std::size_t k = 1; k < length; ++k) {
    const unsigned byte = at(i + k);
    if (byte < (k == 1 ? low : 0x80U) || byte > (k == 1 ? high : 0xBFU)) {
      return 0;
    }
  }
  return length;
}

std::string YamlFields::closest(const std::string& key, const std::set<std::string>& candidates) {
  std::string best;
  std::size_t bestDistance = 0;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = editDistance(lowered(key), lowered(candidate));
    if (best.empty() || distance < bestDistance) {
      best = candidate;
      bestDistance = distance;
    }
  }
  // A misspelling: a few edits, fewer than a third of the name (so "id" is not "to").
  const std::size_t allowed = std::max<std::size_t>(1, std::min(key.size(), best.size()) / 3);
  return !best.empty() && bestDistance <= allowed ? best : std::string();
}

YAML::Node YamlFields::loadDocument(const std::string* text) const {
  std::string content;
  if (text != nullptr) {
    content = *text;
  } else {
    std::error_code error;
    if (std::filesystem::is_directory(file_, error)) {
      throw ConfigError(file_, 0, 0, "(file)", "is a directory, not a YAML file");
    }
    std::ifstream in(file_, std::ios::binary);
    if (!in) {
      throw ConfigError(file_, 0, 0, "(file)", "cannot open the file");
    }
    std::vector<char> buffer(kMaxFileBytes + 1);
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    if (in.bad()) {
      throw ConfigError(file_, 0, 0, "(file)", "cannot read the file");
    }
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got > kMaxFileBytes) {
      throw ConfigError(file_, 0, 0, "(file)",
                        "larger than " + std::to_string(kMaxFileBytes) + " bytes");
    }
    content.assign(buffer.data(), got);
  }
  for (std::size_t i = 0; i < content.size();) {
    if (content[i] == '\0') {
      const auto place = placeOf(content, i);
      throw ConfigError(file_, place.first, place.second, "(text)",
                        "a NUL byte: the file must be text");
    }
    const std::size_t length = utf8SequenceLength(content, i);
    if (length == 0) {
      const auto place = placeOf(content, i);
      throw ConfigError(
          file_, place.first, place.second, "(text)",
          "invalid UTF-8 (byte " + hexByte(static_cast<unsigned char>(content[i])) + ")");
    }
    i += length;
  }
  YAML::Node root;
  try {
    root = YAML::Load(content);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file_, e.mark.line + 1, e.mark.column + 1, "(syntax)", e.msg);
  }
  checkKeys(root, "");
  return root;
}

// Keys must be plain scalars and unique within their mapping (yaml-cpp keeps both of a repeated
// key and lookups see the first: a second value would be ignored silently).
void YamlFields::checkKeys(const YAML::Node& node, const std::string& path) const {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      checkKeys(node[i], index(path, i));
    }
    return;
  }
  if (!node.IsMap()) {
    return;
  }
  std::map<std::string, int> lines;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) {
      fail(it->first, node, path.empty() ? std::string("(document)") : path,
           "a key must be a plain name");
    }
    const std::string key = it->first.Scalar();
    const std::string field = join(path, key);
    const auto inserted = lines.emplace(key, it->first.Mark().line + 1);
    if (!inserted.second) {
      fail(it->first, node, field,
           "duplicate key (first at line " + std::to_string(inserted.first->second) + ")");
    }
    checkKeys(it->second, field);
  }
}

void YamlFields::consult(const YAML::Node& map, const char* key) const {
  if (map.IsDefined() && map.IsMap()) {
    consulted_[map.Mark().pos].insert(key);
  }
}

void YamlFields::requireAllKeysRead(const YAML::Node& root) const {
  struct Walker {
    const YamlFields& f;
    void walk(const YAML::Node& node, const std::string& path) const {
      if (node.IsSequence()) {
        for (std::size_t i = 0; i < node.size(); ++i) {
          walk(node[i], index(path, i));
        }
        return;
      }
      if (!node.IsMap()) {
        return;
      }
      const auto asked = f.consulted_.find(node.Mark().pos);
      if (asked == f.consulted_.end()) {
        return;  // a mapping the loader never looked into (it refused its place already)
      }
      for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string key = it->first.Scalar();
        if (asked->second.count(key) == 0) {
          std::string list;
          for (const std::string& name : asked->second) {
            list += (list.empty() ? "" : ", ") + name;
          }
          const std::string near = closest(key, asked->second);
          f.fail(it->first, node, join(path, key),
                 "unknown field" +
                     (near.empty() ? std::string() : "; did you mean '" + near + "'?") +
                     " (expected " + list + ")");
        }
        walk(it->second, join(path, key));
      }
    }
  };
  Walker{*this}.walk(root, "");
}

void YamlFields::fail(const YAML::Node& at, const std::string& field,
                      const std::string& problem) const {
  if (hasMark(at)) {
    throw ConfigError(file_, at.Mark().line + 1, at.Mark().column + 1, field, problem);
  }
  throw ConfigError(file_, 0, 0, field, problem);
}

void YamlFields::fail(const YAML::Node& at, const YAML::Node& fallback, const std::string& field,
                      const std::string& problem) const {
  fail(hasMark(at) ? at : fallback, field, problem);
}

std::string YamlFields::join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string YamlFields::index(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

void YamlFields::requireMap(const YAML::Node& node, const std::string& path) const {
  if (!node.IsMap()) {
    fail(node, path.empty() ? std::string("(document)") : path, "expected a mapping");
  }
}

void YamlFields::requireSequence(const YAML::Node& node, const std::string& path) const {
  if (!node.IsSequence()) {
    fail(node, path, "expected a sequence");
  }
}

bool YamlFields::has(const YAML::Node& map, const char* key) const {
  consult(map, key);
  return map.IsMap() && map[key].IsDefined() && !map[key].IsNull();
}

YAML::Node YamlFields::required(const YAML::Node& map, const std::string& path,
                                const char* key) const {
  requireMap(map, path);
  consult(map, key);
  const YAML::Node node = map[key];
  if (!node.IsDefined() || node.IsNull()) {
    // A misspelt key is the likely cause: name it rather than the absence.
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string other = it->first.Scalar();
      if (other != key && consulted_[map.Mark().pos].count(other) == 0 &&
          !closest(other, {key}).empty()) {
        fail(it->first, map, join(path, other),
             std::string("unknown field; did you mean '") + key + "'? (" + key + " is required)");
      }
    }
    fail(map, join(path, key), "missing required field");
  }
  return node;
}

double YamlFields::scalarNumber(const YAML::Node& node, const YAML::Node& parent,
                                const std::string& field, double min, double max) const {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    fail(node, parent, field, "expected a number");
  }
  if (value < min || value > max) {
    fail(node, parent, field,
         "value " + formatNumber(value) + " outside [" + formatNumber(min) + ", " +
             formatNumber(max) + "]");
  }
  return value;
}

double YamlFields::number(const YAML::Node& map, const std::string& path, const char* key,
                          double min, double max) const {
  return scalarNumber(required(map, path, key), map, join(path, key), min, max);
}

double YamlFields::numberOr(const YAML::Node& map, const std::string& path, const char* key,
                            double fallback, double min, double max) const {
  requireMap(map, path);
  return has(map, key) ? number(map, path, key, min, max) : fallback;
}

long long YamlFields::integer(const YAML::Node& map, const std::string& path, const char* key,
                              long long min, long long max) const {
  const YAML::Node node = required(map, path, key);
  long long value = 0;
  if (!node.IsScalar() || !YAML::convert<long long>::decode(node, value)) {
    fail(node, map, join(path, key), "expected an integer");
  }
  if (value < min || value > max) {
    fail(node, map, join(path, key),
         "value " + std::to_string(value) + " outside [" + std::to_string(min) + ", " +
             std::to_string(max) + "]");
  }
  return value;
}

long long YamlFields::integerOr(const YAML::Node& map, const std::string& path, const char* key,
                                long long fallback, long long min, long long max) const {
  requireMap(map, path);
  return has(map, key) ? integer(map, path, key, min, max) : fallback;
}

std::string YamlFields::text(const YAML::Node& map, const std::string& path,
                             const char* key) const {
  const YAML::Node node = required(map, path, key);
  if (!node.IsScalar() || node.Scalar().empty()) {
    fail(node, map, join(path, key), "expected a non-empty string");
  }
  return node.Scalar();
}

std::string YamlFields::textOr(const YAML::Node& map, const std::string& path, const char* key,
                               const std::string& fallback) const {
  requireMap(map, path);
  return has(map, key) ? text(map, path, key) : fallback;
}

bool YamlFields::flagOr(const YAML::Node& map, const std::string& path, const char* key,
                        bool fallback) const {
  requireMap(map, path);
  if (!has(map, key)) {
    return fallback;
  }
  const YAML::Node node = map[key];
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    fail(node, map, join(path, key), "expected true or false");
  }
  return value;
}

double YamlFields::parameter(const YAML::Node& map, const std::string& path, const char* key,
                             double min, double max) const {
  const YAML::Node node = required(map, path, key);
  const std::string field = join(path, key);
  if (!node.IsMap()) {
    fail(node, map, field, "expected {value: <number>, source: <why>}");
  }
  const double value = number(node, field, "value", min, max);
  text(node, field, "source");
  return value;
}

}  // namespace hil::sim
