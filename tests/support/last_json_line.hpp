// The last non-empty line of a program's output as JSON (jointctl prints one object per line;
// `move --wait` ends with the finished line): a null value when it is not JSON.
#pragma once

#include <sstream>
#include <string>

#include "tools/json.hpp"

namespace jointd::test {

inline json::Value last_json_line(const std::string& out) {
  std::istringstream in(out);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  auto v = json::parse(last, nullptr);
  return v ? *v : json::Value();
}

}  // namespace jointd::test
