#include "tools/jsonl.hpp"

#include <istream>
#include <ostream>

#include "cli/suggest.hpp"

namespace jointd::tools {

namespace {

bool blank(std::string_view line) {
  for (char c : line) {
    if (c != ' ' && c != '\t' && c != '\r') return false;
  }
  return true;
}

std::string error_line(std::size_t line_no, std::string_view what,
                       const json::Value* fields = nullptr) {
  json::Value e = json::Value::object();
  e["error"] = "line " + std::to_string(line_no) + ": " + std::string(what);
  if (fields && fields->is_object())
    for (const auto& [key, value] : fields->items()) e[key] = value;
  return json::dump(e);
}

}  // namespace

int run_jsonl(std::istream& in, std::ostream& out, const LineHandler& handle) {
  bool any_failed = false;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (blank(line)) continue;
    std::string text;
    bool failed = true;
    json::ParseError perr;
    const std::optional<json::Value> input = json::parse(line, &perr);
    if (!input) {
      text = error_line(line_no, "invalid JSON at column " + std::to_string(perr.column) + ": " +
                                     perr.reason);
    } else if (!input->is_object()) {
      text = error_line(line_no, "expected a JSON object, found " + json::describe(*input));
    } else {
      try {
        const json::Value result = handle(*input);
        if (result.is_object()) {
          text = json::dump(result);
          failed = false;
        } else {
          text = error_line(line_no, "internal error: the command produced " +
                                         json::describe(result) + " instead of an object");
        }
      } catch (const LineRefused& e) {
        text = error_line(line_no, e.what(), &e.fields);
      } catch (const std::exception& e) {
        text = error_line(line_no, e.what());
      } catch (...) {
        text = error_line(line_no, "internal error: unknown exception");
      }
    }
    any_failed = any_failed || failed;
    text += '\n';
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) return 1;
  }
  return any_failed ? 1 : 0;
}

// ---------------------------------------------------------------------------------------------
// Input helpers

namespace {

std::string key_name(std::string_view key) {
  return "key '" + std::string(key) + "'";
}

std::string numbers_wanted(std::size_t n) {
  if (n == 0) return "an array of numbers";
  if (n == 1) return "an array of 1 number";
  return "an array of " + std::to_string(n) + " numbers";
}

std::string elements(std::size_t n) {
  if (n == 0) return "an empty array";
  return std::to_string(n) + (n == 1 ? " element" : " elements");
}

const json::Value& object_of(const json::Value& obj) {
  if (!obj.is_object()) throw InputError("expected a JSON object, found " + json::describe(obj));
  return obj;
}

// The value at key, or nullptr if absent or null (optional getters treat both as not given).
const json::Value* optional_member(const json::Value& obj, std::string_view key) {
  const json::Value* v = json::find(object_of(obj), key);
  return (v == nullptr || v->is_null()) ? nullptr : v;
}

const json::Value& required_member(const json::Value& obj, std::string_view key,
                                   const std::string& wanted) {
  const json::Value* v = json::find(object_of(obj), key);
  if (v == nullptr) throw InputError("missing " + key_name(key) + ": expected " + wanted);
  return *v;
}

[[noreturn]] void wrong(std::string_view what, const std::string& wanted,
                        const std::string& found) {
  throw InputError(std::string(what) + ": expected " + wanted + ", found " + found);
}

double number_of(const json::Value& v, std::string_view key) {
  if (!v.is_number()) wrong(key_name(key), "a number", json::describe(v));
  return v.get<double>();
}

std::vector<double> vector_of(const json::Value& v, std::string_view key, std::size_t n) {
  const std::string wanted = numbers_wanted(n);
  if (!v.is_array()) wrong(key_name(key), wanted, json::describe(v));
  const json::Value& a = v;
  if (n != 0 && a.size() != n) wrong(key_name(key), wanted, elements(a.size()));
  std::vector<double> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_number()) {
      wrong(key_name(key) + " element [" + std::to_string(i) + "]", "a number",
            json::describe(a[i]));
    }
    out.push_back(a[i].get<double>());
  }
  return out;
}

}  // namespace

double get_number(const json::Value& obj, std::string_view key) {
  return number_of(required_member(obj, key, "a number"), key);
}

std::optional<double> get_optional_number(const json::Value& obj, std::string_view key) {
  const json::Value* v = optional_member(obj, key);
  if (v == nullptr) return std::nullopt;
  return number_of(*v, key);
}

std::vector<double> get_vector(const json::Value& obj, std::string_view key, std::size_t n) {
  return vector_of(required_member(obj, key, numbers_wanted(n)), key, n);
}

std::optional<std::vector<double>> get_optional_vector(const json::Value& obj, std::string_view key,
                                                       std::size_t n) {
  const json::Value* v = optional_member(obj, key);
  if (v == nullptr) return std::nullopt;
  return vector_of(*v, key, n);
}

std::string get_string(const json::Value& obj, std::string_view key) {
  const json::Value& v = required_member(obj, key, "a string");
  if (!v.is_string()) wrong(key_name(key), "a string", json::describe(v));
  return v.get<std::string>();
}

std::optional<std::string> get_optional_string(const json::Value& obj, std::string_view key) {
  const json::Value* v = optional_member(obj, key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_string()) wrong(key_name(key), "a string", json::describe(*v));
  return v->get<std::string>();
}

bool get_bool(const json::Value& obj, std::string_view key) {
  const json::Value& v = required_member(obj, key, "true or false");
  if (!v.is_boolean()) wrong(key_name(key), "true or false", json::describe(v));
  return v.get<bool>();
}

std::optional<bool> get_optional_bool(const json::Value& obj, std::string_view key) {
  const json::Value* v = optional_member(obj, key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_boolean()) wrong(key_name(key), "true or false", json::describe(*v));
  return v->get<bool>();
}

Eigen::MatrixXd get_matrix(const json::Value& obj, std::string_view key, int rows, int cols) {
  const std::string wanted = "a " + std::to_string(rows) + "x" + std::to_string(cols) +
                             " matrix (an array of " + std::to_string(rows) + " rows of " +
                             std::to_string(cols) + " numbers)";
  const json::Value& v = required_member(obj, key, wanted);
  if (!v.is_array()) wrong(key_name(key), wanted, json::describe(v));
  const json::Value& a = v;
  if (a.size() != static_cast<std::size_t>(rows)) {
    wrong(key_name(key), wanted, std::to_string(a.size()) + (a.size() == 1 ? " row" : " rows"));
  }
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r) {
    const json::Value& row = a[static_cast<std::size_t>(r)];
    const std::string where = key_name(key) + " row [" + std::to_string(r) + "]";
    if (!row.is_array())
      wrong(where, numbers_wanted(static_cast<std::size_t>(cols)), json::describe(row));
    const json::Value& ra = row;
    if (ra.size() != static_cast<std::size_t>(cols)) {
      wrong(where, numbers_wanted(static_cast<std::size_t>(cols)), elements(ra.size()));
    }
    for (int c = 0; c < cols; ++c) {
      const json::Value& e = ra[static_cast<std::size_t>(c)];
      if (!e.is_number()) {
        wrong(key_name(key) + " element [" + std::to_string(r) + "][" + std::to_string(c) + "]",
              "a number", json::describe(e));
      }
      m(r, c) = e.get<double>();
    }
  }
  return m;
}

void check_keys(const json::Value& obj, std::initializer_list<std::string_view> known) {
  for (const auto& [key, value] : object_of(obj).items()) {
    bool ok = false;
    for (std::string_view k : known) ok = ok || k == key;
    if (ok) continue;
    std::vector<std::string> names(known.begin(), known.end());
    const std::string shown = key.size() > 40 ? key.substr(0, 40) + "..." : key;
    throw InputError("unknown " + key_name(shown) + cli::did_you_mean(key, names) +
                     "; known keys: " + cli::listed(names));
  }
}

// ---------------------------------------------------------------------------------------------
// Output helpers

json::Value to_json(const std::vector<double>& v) {
  json::Value out = json::Value::array();
  for (double d : v) out.push_back(d);
  return out;
}

json::Value to_json(const Eigen::MatrixXd& m) {
  json::Value out = json::Value::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    json::Value row = json::Value::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace jointd::tools
