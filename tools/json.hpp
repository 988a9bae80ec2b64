// JSON values, a strict RFC 8259 parser and a compact writer, for jointctl's JSON Lines I/O.
//
// Parser (strict): exactly one JSON text, optionally surrounded by whitespace (space, tab, LF, CR).
// Rejected, with the byte offset, line, column, what was expected and what was found:
//   * NaN / Infinity and any other non-JSON literal, leading '+', leading zeros, "1.", ".5";
//   * numbers whose magnitude overflows a double (1e400); numbers that underflow read as ±0;
//   * trailing characters after the value, trailing commas;
//   * raw control characters (U+0000..U+001F) inside strings, unknown escapes, lone or reversed
//     UTF-16 surrogates in \u escapes, invalid UTF-8 (overlong forms, encoded surrogates, >
//     U+10FFFF), a UTF-8 byte order mark;
//   * nesting deeper than kMaxDepth (64) arrays/objects;
//   * duplicate keys in one object. RFC 8259 only says keys SHOULD be unique; an operator tool must
//     not silently pick one of two "q"s, so we refuse them.
//
// Writer: compact (no spaces), object members in insertion order, numbers in the shortest form
// that reads back to the same double (std::to_chars). Non-finite numbers (NaN, ±inf) cannot be
// written as JSON and are written as null. Strings escape '"', '\\' and control characters; any
// invalid UTF-8 in a string is written as U+FFFD, so dump() always produces valid JSON.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace jointd::json {

inline constexpr int kMaxDepth = 64;

enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

// "null", "a boolean", "a number", "a string", "an array", "an object".
std::string_view type_name(Type type);

class Value;
using Array = std::vector<Value>;
using Member = std::pair<std::string, Value>;
using Object = std::vector<Member>;  // insertion order; keys unique when built by parse()

// Thrown by the as_*() accessors (and operator[] / push_back) on a value of another type.
struct TypeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Value {
 public:
  Value() = default;
  Value(std::nullptr_t) {}
  Value(bool b) : data_(b) {}
  Value(double d) : data_(d) {}
  Value(int i) : data_(static_cast<double>(i)) {}
  // Other integer types (std::size_t, long, ...) without ambiguity; stored as double.
  template <class T>
  requires(std::is_integral_v<T> && !std::is_same_v<T, bool> && !std::is_same_v<T, int>) Value(T i)
      : data_(static_cast<double>(i)) {}
  Value(std::string s) : data_(std::move(s)) {}
  Value(std::string_view s) : data_(std::string(s)) {}
  Value(const char* s) : data_(std::string(s)) {}
  Value(Array a) : data_(std::move(a)) {}
  Value(Object o) : data_(std::move(o)) {}

  static Value array() { return Value(Array{}); }
  static Value object() { return Value(Object{}); }

  Type type() const { return static_cast<Type>(data_.index()); }
  bool is_null() const { return type() == Type::kNull; }
  bool is_bool() const { return type() == Type::kBool; }
  bool is_number() const { return type() == Type::kNumber; }
  bool is_string() const { return type() == Type::kString; }
  bool is_array() const { return type() == Type::kArray; }
  bool is_object() const { return type() == Type::kObject; }

  // Throw TypeError ("expected a number, found a string") on another type.
  double as_number() const;
  bool as_bool() const;
  const std::string& as_string() const;
  const Array& as_array() const;
  Array& as_array();
  const Object& as_object() const;
  Object& as_object();

  // Object member by key; nullptr if absent or if this is not an object.
  const Value* find(std::string_view key) const;
  // Object insert-or-get (a null value becomes an empty object first); TypeError on other types.
  Value& operator[](std::string_view key);
  // Array element, bounds-checked (std::out_of_range); TypeError if this is not an array.
  // (Also keeps v[0] from converting 0 to a null string_view key.)
  Value& operator[](std::size_t index);
  const Value& operator[](std::size_t index) const;
  // Array append (a null value becomes an empty array first); TypeError on other types.
  void push_back(Value v);

  // Elements of an array or members of an object; 0 for other types.
  std::size_t size() const;

  // Deep equality; object member order matters (parse and dump preserve it).
  friend bool operator==(const Value& a, const Value& b);

 private:
  // Alternative order matches Type.
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> data_{nullptr};
};

struct ParseError {
  std::size_t offset = 0;  // 0-based byte offset into the text
  std::size_t line = 1;    // 1-based
  std::size_t column = 1;  // 1-based, in characters (UTF-8 code points) from the line start
  std::string expected;    // e.g. "',' or ']'"
  std::string found;       // e.g. "'NaN' (non-finite numbers are not JSON)", "end of input"

  // "line 1, column 7: expected a JSON value, found 'NaN' (non-finite numbers are not JSON)"
  std::string message() const;
};

// Parses exactly one JSON text. On failure returns nullopt and, if error is not null, fills it.
std::optional<Value> parse(std::string_view text, ParseError* error = nullptr);

// Compact JSON text (see the writer notes at the top).
std::string dump(const Value& value);

// A number, or null for ±∞ / NaN (JSON has neither: "no limit", "rigid").
Value finite_or_null(double v);
// Appends the compact JSON text to out.
void dump_to(const Value& value, std::string& out);

// Short description of a value for error messages: "null", "true", "3.5", "a string \"abc\"",
// "an array of 5 elements", "an object".
std::string describe(const Value& value);

}  // namespace jointd::json
