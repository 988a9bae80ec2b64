// Changes scalar values in a YAML text the way a person would: in place where the key is, as a
// new line (or a new `key: value` in a flow map) where it is not — every comment, blank line and
// layout elsewhere kept, which yaml-cpp's emitter cannot do. For `jointctl param save`.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace jointd::config {

struct YamlEdit {
  // Map keys from the root; "[name=j1]" selects the element of a sequence of maps by its name.
  std::vector<std::string> path;
  std::string value;  // the new scalar (or flow sequence) as it is to be written
};

// Throws std::runtime_error saying which key could not be written and why (a block sequence in
// the way, a path through a scalar, a text yaml-cpp cannot parse).
std::string apply_yaml_edit(const std::string& text, const YamlEdit& edit);

}  // namespace jointd::config
