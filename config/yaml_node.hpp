// A checked view of a yaml-cpp node: every accessor validates type and range and, on a problem,
// records it (file:line:column, key path, expected, found) and returns a harmless default, so a
// loader reads the whole file and reports every problem at once.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/diagnostics.hpp"

namespace jointd::config {

class MapReader;

class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string path, Diagnostics* diag);
  // A stand-in for a missing key: reads as defaults and reports nothing more.
  static YamlNode missing(std::string path, Diagnostics* diag);
  bool is_missing() const { return missing_; }

  const std::string& path() const { return path_; }
  const YAML::Node& raw() const { return node_; }
  int line() const;
  int column() const;
  Mark mark() const { return Mark{line(), column(), path_}; }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return node_.IsNull(); }

  // Scalars. A number must be finite ("nan", ".inf" are reported).
  double number() const;
  double positive() const;                       // > 0
  double non_negative() const;                   // >= 0
  double number_in(double lo, double hi) const;  // lo <= x <= hi
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const;
  bool boolean() const;
  std::string string() const;
  // One of the given words; returns its index (0 on a problem).
  std::size_t choice(std::initializer_list<std::string_view> words) const;
  // An angle: a plain number is radians; "90 deg" / "90deg" is degrees.
  double angle() const;

  // Sequences.
  std::size_t size() const;  // 0 (and a problem) if not a sequence
  YamlNode element(std::size_t i) const;
  std::vector<YamlNode> elements() const;
  // A sequence of exactly n numbers (n = 0: any length).
  std::vector<double> numbers(std::size_t n = 0) const;
  std::vector<double> angles(std::size_t n = 0) const;
  template <std::size_t N>
  std::array<double, N> fixed_numbers() const {
    std::array<double, N> out{};
    const std::vector<double> v = numbers(N);
    for (std::size_t i = 0; i < N && i < v.size(); ++i) out[i] = v[i];
    return out;
  }

  // Records a problem at this node.
  void problem(std::string expected, std::string found = {}) const;
  // What the node holds, for messages: the scalar text, "a map", "a sequence", "nothing".
  std::string describe() const;

  Diagnostics* diagnostics() const { return diag_; }

 private:
  friend class MapReader;
  YAML::Node node_;
  std::string path_;
  Diagnostics* diag_;
  bool missing_ = false;
};

// Reads a map: required/optional keys; finish() (or the destructor) reports every key that was
// not asked for as unknown, with the nearest known key as a hint, so typos never pass silently.
class MapReader {
 public:
  explicit MapReader(const YamlNode& node);
  MapReader(const MapReader&) = delete;
  MapReader& operator=(const MapReader&) = delete;
  ~MapReader();

  bool valid() const { return valid_; }
  bool has(std::string_view key) const;
  // Missing → problem, and a null node that reports nothing more.
  YamlNode required(std::string_view key);
  std::optional<YamlNode> optional(std::string_view key);
  // Accept a key without reading it (a later stage reads it).
  void allow(std::string_view key);
  void finish();

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    int line;
    int column;
    bool used;
  };
  std::string child_path(std::string_view key) const;

  YamlNode node_;
  std::vector<Entry> entries_;
  std::vector<std::string> asked_;
  bool valid_ = false;
  bool finished_ = false;
};

// Parses a file or a string into a root node; syntax errors become problems with their position.
// Returns nullopt when the text could not be parsed (the problem is in diag).
std::optional<YAML::Node> parse_yaml_file(const std::string& file, Diagnostics& diag);
std::optional<YAML::Node> parse_yaml_string(const std::string& text, Diagnostics& diag);

}  // namespace jointd::config
