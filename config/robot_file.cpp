#include "config/robot_file.hpp"

namespace jointd::config {

RobotFile RobotFile::open(const std::string& file) {
  RobotFile f(file);
  f.root_ = parse_yaml_file(file, *f.diag_);
  const std::size_t slash = file.rfind('/');
  f.dir_ = slash == std::string::npos ? "." : file.substr(0, slash);
  return f;
}

RobotFile RobotFile::from_string(const std::string& text, const std::string& name) {
  RobotFile f(name);
  f.root_ = parse_yaml_string(text, *f.diag_);
  return f;
}

YamlNode RobotFile::root() const {
  return root_ ? YamlNode(*root_, "", diag_.get()) : YamlNode::missing("", diag_.get());
}

std::optional<YamlNode> RobotFile::section(const char* key) const {
  if (!root_ || !root_->IsMap() || !(*root_)[key]) return std::nullopt;
  return YamlNode((*root_)[key], key, diag_.get());
}

}  // namespace jointd::config
