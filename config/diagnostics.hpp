// Config problems with file, line, key path, what was expected and what was found.
// The loaders collect every problem of a file before failing, so a user fixes them in one pass.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace jointd::config {

struct Problem {
  std::string file;
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based; 0 = unknown
  std::string path;      // key path, e.g. "joints[2].limits.velocity"
  std::string expected;  // e.g. "a positive number"
  std::string found;     // e.g. "-3"

  // "puma560.yaml:14:7: joints[2].limits.velocity: expected a positive number, found -3"
  std::string str() const;
  // Without the place: "joints[2].limits.velocity: expected a positive number, found -3"
  std::string sentence() const;
};

// Where a key stood, kept with a value a later stage checks (a drive's name against the buses,
// an EDS path), so its problem still names file:line:col.
struct Mark {
  int line = 0;
  int column = 0;
  std::string path;
};

class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Problem> problems);
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

// Collects problems; loaders call throw_if_any() once they have read the whole file.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}
  void add(int line, int column, std::string path, std::string expected, std::string found);
  void add(const Mark& at, std::string expected, std::string found) {
    add(at.line, at.column, at.path, std::move(expected), std::move(found));
  }
  const std::string& file() const { return file_; }
  bool empty() const { return problems_.empty(); }
  std::size_t size() const { return problems_.size(); }
  void throw_if_any() const;

 private:
  std::string file_;
  std::vector<Problem> problems_;
};

}  // namespace jointd::config
