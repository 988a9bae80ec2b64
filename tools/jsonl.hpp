// JSON Lines driver and checked input/output helpers for jointctl's offline calculators
// (interfaces.md: one JSON object per input line -> one JSON object per output line, in order).
//
// run_jsonl rules:
//   * Lines are split on '\n'; a trailing '\r' is JSON whitespace, so CRLF files work.
//   * Blank lines (empty or only whitespace) are skipped and produce no output line; line numbers
//     in messages still count them, so "line N" is the line an editor shows.
//   * A line that is not valid JSON, or is JSON but not an object, gets {"error": "line N: ..."}
//     and the batch continues. So does a line whose handler throws (InputError or any
//     std::exception; its message follows "line N: "; LineRefused adds its fields).
//   * Each output line is flushed at once: scripts may drive jointctl interactively over a pipe.
//   * Returns 0 if every line succeeded, 1 if any failed (or if writing the output failed).
//   * A handler must return a JSON object; anything else is reported as an error line.
//
// Input helpers read a key of a line's object and throw InputError naming the key, what was
// expected and what was found: "key 'q': expected an array of 6 numbers, found 5 elements".
// For the optional getters an absent key and an explicit null both mean "not given".
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tools/json.hpp"

namespace jointd::tools {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A well-formed line the command refuses (the planner cannot plan it): answered with the one
// error shape, {"error": "line N: <sentence>"}, plus machine-readable `fields` beside it (plan's
// "result" name and "joint"); the line counts as failed.
struct LineRefused : InputError {
  LineRefused(const std::string& what, json::Value extra)
      : InputError(what), fields(std::move(extra)) {}
  json::Value fields;  // an object
};

using LineHandler = std::function<json::Value(const json::Value&)>;

int run_jsonl(std::istream& in, std::ostream& out, const LineHandler& handle);

// Numbers (always finite: the parser refuses anything else).
double get_number(const json::Value& obj, std::string_view key);
std::optional<double> get_optional_number(const json::Value& obj, std::string_view key);

// An array of exactly n numbers (n = 0: any length, including empty).
std::vector<double> get_vector(const json::Value& obj, std::string_view key, std::size_t n = 0);
std::optional<std::vector<double>> get_optional_vector(const json::Value& obj, std::string_view key,
                                                       std::size_t n = 0);

std::string get_string(const json::Value& obj, std::string_view key);
std::optional<std::string> get_optional_string(const json::Value& obj, std::string_view key);

bool get_bool(const json::Value& obj, std::string_view key);
std::optional<bool> get_optional_bool(const json::Value& obj, std::string_view key);

// An array of `rows` arrays of `cols` numbers each (matrices are arrays of rows).
Eigen::MatrixXd get_matrix(const json::Value& obj, std::string_view key, int rows, int cols);

// Throws InputError on a key not in `known`, with a "did you mean" hint, so a typo such as
// "q_sed" is reported instead of silently ignored.
void check_keys(const json::Value& obj, std::initializer_list<std::string_view> known);

// Output: a vector as a flat array; a matrix as an array of rows.
json::Value to_json(const std::vector<double>& v);
json::Value to_json(const Eigen::MatrixXd& m);
// Any other Eigen expression (VectorJ, Jacobian, Matrix4d, J.transpose(), ...): compile-time
// column vectors become flat arrays, everything else an array of rows.
template <class Derived>
json::Value to_json(const Eigen::MatrixBase<Derived>& m) {
  json::Value out = json::Value::array();
  if constexpr (Derived::ColsAtCompileTime == 1) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) out.push_back(static_cast<double>(m(i, 0)));
  } else {
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      json::Value row = json::Value::array();
      for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(static_cast<double>(m(r, c)));
      out.push_back(std::move(row));
    }
  }
  return out;
}

}  // namespace jointd::tools
