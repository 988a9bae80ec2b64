// One robot file, parsed once: its root and the one diagnostics list every section's reader adds
// to, so a loader reads each section from the same document and reports every problem of the
// file in one pass (file:line:col, key path). Readers take YamlNodes from here.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "config/diagnostics.hpp"
#include "config/yaml_node.hpp"

namespace jointd::config {

class RobotFile {
 public:
  // Parses; a missing file or a syntax error is recorded (throw_if_any() reports it).
  static RobotFile open(const std::string& file);
  static RobotFile from_string(const std::string& text, const std::string& name);

  // Parsed into a YAML document (false: the problem is in the diagnostics).
  bool parsed() const { return root_.has_value(); }
  // The document's root; a missing node when the text did not parse.
  YamlNode root() const;
  // A top-level key of a map document; nullopt when absent.
  std::optional<YamlNode> section(const char* key) const;
  // The folder relative paths in the file are taken from ("." for a bare name, "" for a string).
  const std::string& dir() const { return dir_; }
  Diagnostics& diagnostics() const { return *diag_; }
  void throw_if_any() const { diag_->throw_if_any(); }

 private:
  explicit RobotFile(const std::string& name) : diag_(std::make_unique<Diagnostics>(name)) {}
  std::unique_ptr<Diagnostics> diag_;  // behind a pointer: YamlNodes hold its address
  std::optional<YAML::Node> root_;
  std::string dir_;
};

}  // namespace jointd::config
