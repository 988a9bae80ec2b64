#include "config/diagnostics.hpp"

#include <utility>

namespace jointd::config {

std::string Problem::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s += ':' + std::to_string(line);
    if (column > 0) s += ':' + std::to_string(column);
  }
  return s + ": " + sentence();
}

std::string Problem::sentence() const {
  std::string s;
  if (!path.empty()) s += path + ": ";
  s += "expected " + expected;
  if (!found.empty()) s += ", found " + found;
  return s;
}

namespace {
std::string join(const std::vector<Problem>& problems) {
  std::string s;
  for (const Problem& p : problems) {
    if (!s.empty()) s += '\n';
    s += p.str();
  }
  return s;
}
}  // namespace

ConfigError::ConfigError(std::vector<Problem> problems)
    : std::runtime_error(join(problems)), problems_(std::move(problems)) {}

void Diagnostics::add(int line, int column, std::string path, std::string expected,
                      std::string found) {
  problems_.push_back(
      Problem{file_, line, column, std::move(path), std::move(expected), std::move(found)});
}

void Diagnostics::throw_if_any() const {
  if (!problems_.empty()) throw ConfigError(problems_);
}

}  // namespace jointd::config
