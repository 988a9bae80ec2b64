#include "tools/json.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <unordered_set>

namespace jointd::json {

std::string_view type_name(Type type) {
  switch (type) {
    case Type::kNull:
      return "null";
    case Type::kBool:
      return "a boolean";
    case Type::kNumber:
      return "a number";
    case Type::kString:
      return "a string";
    case Type::kArray:
      return "an array";
    case Type::kObject:
      return "an object";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// Value

namespace {
[[noreturn]] void type_error(Type wanted, const Value& v) {
  throw TypeError("expected " + std::string(type_name(wanted)) + ", found " + describe(v));
}
}  // namespace

double Value::as_number() const {
  if (const double* d = std::get_if<double>(&data_)) return *d;
  type_error(Type::kNumber, *this);
}
bool Value::as_bool() const {
  if (const bool* b = std::get_if<bool>(&data_)) return *b;
  type_error(Type::kBool, *this);
}
const std::string& Value::as_string() const {
  if (const std::string* s = std::get_if<std::string>(&data_)) return *s;
  type_error(Type::kString, *this);
}
const Array& Value::as_array() const {
  if (const Array* a = std::get_if<Array>(&data_)) return *a;
  type_error(Type::kArray, *this);
}
Array& Value::as_array() {
  if (Array* a = std::get_if<Array>(&data_)) return *a;
  type_error(Type::kArray, *this);
}
const Object& Value::as_object() const {
  if (const Object* o = std::get_if<Object>(&data_)) return *o;
  type_error(Type::kObject, *this);
}
Object& Value::as_object() {
  if (Object* o = std::get_if<Object>(&data_)) return *o;
  type_error(Type::kObject, *this);
}

const Value* Value::find(std::string_view key) const {
  const Object* o = std::get_if<Object>(&data_);
  if (o == nullptr) return nullptr;
  for (const Member& m : *o) {
    if (m.first == key) return &m.second;
  }
  return nullptr;
}

Value& Value::operator[](std::string_view key) {
  if (is_null()) data_ = Object{};
  Object& o = as_object();
  for (Member& m : o) {
    if (m.first == key) return m.second;
  }
  o.emplace_back(std::string(key), Value());
  return o.back().second;
}

namespace {
[[noreturn]] void index_error(std::size_t index, std::size_t size) {
  throw std::out_of_range("index " + std::to_string(index) + " out of range for an array of " +
                          std::to_string(size) + (size == 1 ? " element" : " elements"));
}
}  // namespace

Value& Value::operator[](std::size_t index) {
  Array& a = as_array();
  if (index >= a.size()) index_error(index, a.size());
  return a[index];
}

const Value& Value::operator[](std::size_t index) const {
  const Array& a = as_array();
  if (index >= a.size()) index_error(index, a.size());
  return a[index];
}

void Value::push_back(Value v) {
  if (is_null()) data_ = Array{};
  as_array().push_back(std::move(v));
}

std::size_t Value::size() const {
  if (const Array* a = std::get_if<Array>(&data_)) return a->size();
  if (const Object* o = std::get_if<Object>(&data_)) return o->size();
  return 0;
}

bool operator==(const Value& a, const Value& b) {
  return a.data_ == b.data_;
}

// ---------------------------------------------------------------------------------------------
// Descriptions for messages

namespace {

// Up to max_chars of s, cut at a UTF-8 character boundary, with "..." if shortened.
std::string clip(std::string_view s, std::size_t max_chars) {
  if (s.size() <= max_chars) return std::string(s);
  std::size_t n = max_chars;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return std::string(s.substr(0, n)) + "...";
}

// 'text' (appending, which also keeps GCC 12's -Wrestrict false positive on "'" + s away).
std::string quoted(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '\'';
  out.append(text.data(), text.size());
  out += '\'';
  return out;
}

std::string hex_byte(unsigned char c) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  return std::string("0x") + kHex[c >> 4] + kHex[c & 15];
}

std::string code_point_name(std::uint32_t cp) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string s = "U+";
  int digits = cp > 0xFFFF ? 6 : 4;
  for (int i = digits - 1; i >= 0; --i) s += kHex[(cp >> (4 * i)) & 15];
  return s;
}

}  // namespace

std::string describe(const Value& v) {
  switch (v.type()) {
    case Type::kNull:
      return "null";
    case Type::kBool:
      return v.as_bool() ? "true" : "false";
    case Type::kNumber: {
      std::string s;
      dump_to(v, s);
      return s;
    }
    case Type::kString: {
      std::string s = "a string ";
      dump_to(Value(clip(v.as_string(), 40)), s);
      return s;
    }
    case Type::kArray: {
      const std::size_t n = v.size();
      if (n == 0) return "an empty array";
      return "an array of " + std::to_string(n) + (n == 1 ? " element" : " elements");
    }
    case Type::kObject:
      return "an object";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// Parser

std::string ParseError::message() const {
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": expected " +
         expected + ", found " + found;
}

namespace {

bool is_ws(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// Length of the valid UTF-8 sequence starting at s[i] (RFC 3629 table 3-7), or 0 if invalid.
// The code point goes to *cp.
std::size_t utf8_sequence(std::string_view s, std::size_t i, std::uint32_t* cp) {
  const auto b = [&](std::size_t k) -> unsigned {
    return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0x100u;
  };
  const unsigned c0 = b(0);
  const auto cont = [](unsigned c, unsigned lo, unsigned hi) { return c >= lo && c <= hi; };
  if (c0 < 0x80) {
    *cp = c0;
    return 1;
  }
  if (c0 >= 0xC2 && c0 <= 0xDF) {
    if (!cont(b(1), 0x80, 0xBF)) return 0;
    *cp = ((c0 & 0x1F) << 6) | (b(1) & 0x3F);
    return 2;
  }
  if (c0 >= 0xE0 && c0 <= 0xEF) {
    const unsigned lo = c0 == 0xE0 ? 0xA0 : 0x80;  // no overlong forms
    const unsigned hi = c0 == 0xED ? 0x9F : 0xBF;  // no encoded surrogates
    if (!cont(b(1), lo, hi) || !cont(b(2), 0x80, 0xBF)) return 0;
    *cp = ((c0 & 0x0F) << 12) | ((b(1) & 0x3F) << 6) | (b(2) & 0x3F);
    return 3;
  }
  if (c0 >= 0xF0 && c0 <= 0xF4) {
    const unsigned lo = c0 == 0xF0 ? 0x90 : 0x80;  // no overlong forms
    const unsigned hi = c0 == 0xF4 ? 0x8F : 0xBF;  // nothing above U+10FFFF
    if (!cont(b(1), lo, hi) || !cont(b(2), 0x80, 0xBF) || !cont(b(3), 0x80, 0xBF)) return 0;
    *cp = ((c0 & 0x07) << 18) | ((b(1) & 0x3F) << 12) | ((b(2) & 0x3F) << 6) | (b(3) & 0x3F);
    return 4;
  }
  return 0;
}

void append_utf8(std::uint32_t cp, std::string& out) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  std::optional<Value> run(ParseError* error) {
    Value v;
    bool ok = true;
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") {
      ok = fail(0, "a JSON value", "a UTF-8 byte order mark (not allowed in JSON texts)");
    } else {
      skip_ws();
      ok = parse_value(v, 0);
      if (ok) {
        skip_ws();
        if (pos_ != s_.size()) {
          ok = fail(pos_, "end of input (one JSON value per text)", describe_at(pos_));
        }
      }
    }
    if (ok) return v;
    if (error != nullptr) {
      error_.line = 1;
      std::size_t line_start = 0;
      for (std::size_t i = 0; i < error_.offset && i < s_.size(); ++i) {
        if (s_[i] == '\n') {
          ++error_.line;
          line_start = i + 1;
        }
      }
      error_.column = 1;
      for (std::size_t i = line_start; i < error_.offset && i < s_.size(); ++i) {
        if ((static_cast<unsigned char>(s_[i]) & 0xC0) != 0x80) ++error_.column;
      }
      *error = std::move(error_);
    }
    return std::nullopt;
  }

 private:
  bool fail(std::size_t offset, std::string expected, std::string found) {
    error_.offset = offset;
    error_.expected = std::move(expected);
    error_.found = std::move(found);
    return false;
  }

  void skip_ws() {
    while (pos_ < s_.size() && is_ws(s_[pos_])) ++pos_;
  }

  // What sits at offset i, for "found ...".
  std::string describe_at(std::size_t i) const {
    if (i >= s_.size()) return "end of input";
    const unsigned char c = static_cast<unsigned char>(s_[i]);
    if (c < 0x20 || c == 0x7F) return "control character " + code_point_name(c);
    if (c >= 0x80) {
      std::uint32_t cp = 0;
      const std::size_t n = utf8_sequence(s_, i, &cp);
      if (n == 0) return "byte " + hex_byte(c) + " (invalid UTF-8)";
      return quoted(s_.substr(i, n)) + " (" + code_point_name(cp) + ")";
    }
    // A word-like token: show it whole, and explain the common non-JSON ones.
    std::size_t end = i;
    const auto wordy = [](char ch) {
      return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || is_digit(ch) || ch == '_' ||
             ch == '+' || ch == '-' || ch == '.';
    };
    while (end < s_.size() && wordy(s_[end])) ++end;
    if (end == i) return quoted(s_.substr(i, 1));
    const std::string_view word = s_.substr(i, end - i);
    std::string out = quoted(clip(word, 24));
    if (word == "NaN" || word == "nan" || word == "Infinity" || word == "-Infinity" ||
        word == "inf" || word == "-inf" || word == "+Infinity" || word == "-NaN") {
      out += " (non-finite numbers are not JSON)";
    } else if (word == "True" || word == "False" || word == "None" || word == "Null" ||
               word == "TRUE" || word == "FALSE" || word == "NULL") {
      out += " (JSON literals are true, false and null, in lower case)";
    } else if (word[0] == '+') {
      out += " (JSON numbers have no leading '+')";
    } else if (word[0] == '.') {
      out += " (JSON numbers need a digit before '.')";
    }
    return out;
  }

  bool parse_value(Value& out, int depth) {
    if (pos_ >= s_.size()) return fail(pos_, "a JSON value", "end of input");
    const char c = s_[pos_];
    switch (c) {
      case '{':
        return parse_object(out, depth + 1);
      case '[':
        return parse_array(out, depth + 1);
      case '"': {
        std::string str;
        if (!parse_string(str)) return false;
        out = Value(std::move(str));
        return true;
      }
      case 't':
        return parse_literal("true", Value(true), out);
      case 'f':
        return parse_literal("false", Value(false), out);
      case 'n':
        return parse_literal("null", Value(nullptr), out);
      default:
        if (c == '-' || is_digit(c)) return parse_number(out);
        return fail(pos_, "a JSON value", describe_at(pos_));
    }
  }

  bool parse_literal(std::string_view word, Value v, Value& out) {
    if (s_.substr(pos_, word.size()) != word) return fail(pos_, "a JSON value", describe_at(pos_));
    // "nullx", "true1": the literal must end here.
    const std::size_t end = pos_ + word.size();
    if (end < s_.size()) {
      const char n = s_[end];
      if ((n >= 'a' && n <= 'z') || (n >= 'A' && n <= 'Z') || is_digit(n) || n == '_') {
        return fail(pos_, "a JSON value", describe_at(pos_));
      }
    }
    pos_ = end;
    out = std::move(v);
    return true;
  }

  bool depth_ok(int depth) {
    if (depth <= kMaxDepth) return true;
    std::string found = "'?' opening level ";
    found[1] = s_[pos_];
    found += std::to_string(depth);
    return fail(pos_, "nesting at most " + std::to_string(kMaxDepth) + " arrays/objects deep",
                std::move(found));
  }

  bool parse_array(Value& out, int depth) {
    if (!depth_ok(depth)) return false;
    ++pos_;  // '['
    Array arr;
    skip_ws();
    if (pos_ < s_.size() && s_[pos_] == ']') {
      ++pos_;
      out = Value(std::move(arr));
      return true;
    }
    for (;;) {
      skip_ws();
      if (pos_ < s_.size() && s_[pos_] == ']' && !arr.empty()) {
        return fail(pos_, "a JSON value", "']' (trailing comma)");
      }
      Value element;
      if (!parse_value(element, depth)) return false;
      arr.push_back(std::move(element));
      skip_ws();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < s_.size() && s_[pos_] == ']') {
        ++pos_;
        out = Value(std::move(arr));
        return true;
      }
      return fail(pos_, "',' or ']'", describe_at(pos_));
    }
  }

  bool parse_object(Value& out, int depth) {
    if (!depth_ok(depth)) return false;
    ++pos_;  // '{'
    Object obj;
    // Duplicate check: a linear scan for small objects, a hash set once they grow, so a
    // hostile object with many keys stays O(n).
    std::unordered_set<std::string> seen;
    constexpr std::size_t kLinearLimit = 16;
    skip_ws();
    if (pos_ < s_.size() && s_[pos_] == '}') {
      ++pos_;
      out = Value(std::move(obj));
      return true;
    }
    for (;;) {
      skip_ws();
      if (pos_ >= s_.size() || s_[pos_] != '"') {
        std::string found = describe_at(pos_);
        if (pos_ < s_.size() && s_[pos_] == '}' && !obj.empty()) found += " (trailing comma)";
        return fail(pos_, "a string key", found);
      }
      const std::size_t key_offset = pos_;
      std::string key;
      if (!parse_string(key)) return false;
      bool duplicate = false;
      if (!seen.empty()) {
        duplicate = !seen.insert(key).second;
      } else {
        for (const Member& m : obj) duplicate = duplicate || m.first == key;
        if (!duplicate && obj.size() + 1 >= kLinearLimit) {
          for (const Member& m : obj) seen.insert(m.first);
          seen.insert(key);
        }
      }
      if (duplicate) {
        return fail(key_offset, "unique keys in an object", "a second key " + dump(Value(key)));
      }
      skip_ws();
      if (pos_ >= s_.size() || s_[pos_] != ':') {
        return fail(pos_, "':' after key " + dump(Value(key)), describe_at(pos_));
      }
      ++pos_;
      skip_ws();
      Value member;
      if (!parse_value(member, depth)) return false;
      obj.emplace_back(std::move(key), std::move(member));
      skip_ws();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < s_.size() && s_[pos_] == '}') {
        ++pos_;
        out = Value(std::move(obj));
        return true;
      }
      return fail(pos_, "',' or '}'", describe_at(pos_));
    }
  }

  // Four hex digits at pos_ (after "\u").
  bool parse_hex4(std::uint32_t* out) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) {
      if (pos_ >= s_.size()) return fail(pos_, "4 hex digits after \\u", "end of input");
      const char c = s_[pos_];
      std::uint32_t d = 0;
      if (c >= '0' && c <= '9') {
        d = static_cast<std::uint32_t>(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        d = static_cast<std::uint32_t>(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        d = static_cast<std::uint32_t>(c - 'A' + 10);
      } else {
        return fail(pos_, "4 hex digits after \\u", describe_at(pos_));
      }
      v = v * 16 + d;
      ++pos_;
    }
    *out = v;
    return true;
  }

  bool parse_string(std::string& out) {
    ++pos_;  // opening quote
    for (;;) {
      // Plain run: printable ASCII other than '"' and '\\'.
      const std::size_t run = pos_;
      while (pos_ < s_.size()) {
        const unsigned char c = static_cast<unsigned char>(s_[pos_]);
        if (c < 0x20 || c >= 0x80 || c == '"' || c == '\\') break;
        ++pos_;
      }
      out.append(s_.data() + run, pos_ - run);
      if (pos_ >= s_.size()) return fail(pos_, "'\"' closing the string", "end of input");
      const unsigned char c = static_cast<unsigned char>(s_[pos_]);
      if (c == '"') {
        ++pos_;
        return true;
      }
      if (c < 0x20) {
        return fail(pos_, "a printable character (control characters in strings must be escaped)",
                    "control character " + code_point_name(c));
      }
      if (c >= 0x80) {
        std::uint32_t cp = 0;
        const std::size_t n = utf8_sequence(s_, pos_, &cp);
        if (n == 0) return fail(pos_, "valid UTF-8", "byte " + hex_byte(c));
        out.append(s_.data() + pos_, n);
        pos_ += n;
        continue;
      }
      // Escape.
      const std::size_t esc = pos_;
      ++pos_;
      if (pos_ >= s_.size()) return fail(pos_, "an escape character after '\\'", "end of input");
      const char e = s_[pos_++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          std::uint32_t cp = 0;
          if (!parse_hex4(&cp)) return false;
          if (cp >= 0xDC00 && cp <= 0xDFFF) {
            return fail(esc, "a high surrogate (\\uD800-\\uDBFF) before a low surrogate",
                        "a lone low surrogate '" + std::string(s_.substr(esc, 6)) + "'");
          }
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            const std::string high(s_.substr(esc, 6));
            if (s_.substr(pos_, 2) != "\\u") {
              return fail(pos_, "a low surrogate escape (\\uDC00-\\uDFFF) after '" + high + "'",
                          describe_at(pos_));
            }
            const std::size_t low_at = pos_;
            pos_ += 2;
            std::uint32_t low = 0;
            if (!parse_hex4(&low)) return false;
            if (low < 0xDC00 || low > 0xDFFF) {
              return fail(low_at, "a low surrogate escape (\\uDC00-\\uDFFF) after '" + high + "'",
                          quoted(s_.substr(low_at, 6)));
            }
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          append_utf8(cp, out);
          break;
        }
        default:
          pos_ = esc + 1;
          return fail(esc, "an escape: \\\" \\\\ \\/ \\b \\f \\n \\r \\t or \\uXXXX",
                      "'\\" + (static_cast<unsigned char>(e) < 0x80 && e >= 0x20
                                   ? std::string(1, e) + "'"
                                   : std::string("' then ") + describe_at(esc + 1)));
      }
    }
  }

  bool parse_number(Value& out) {
    const std::size_t start = pos_;
    if (s_[pos_] == '-') ++pos_;
    if (pos_ >= s_.size() || !is_digit(s_[pos_])) {
      return fail(pos_, "a digit after '-'", describe_at(pos_));
    }
    // Decimal exponent of the leading significant digit, to tell overflow from underflow.
    long long lead = 0;
    bool nonzero = false;
    if (s_[pos_] == '0') {
      ++pos_;
      if (pos_ < s_.size() && is_digit(s_[pos_])) {
        return fail(start, "a number without leading zeros", describe_at(start));
      }
    } else {
      while (pos_ < s_.size() && is_digit(s_[pos_])) {
        if (nonzero) ++lead;
        nonzero = true;
        ++pos_;
      }
    }
    if (pos_ < s_.size() && s_[pos_] == '.') {
      ++pos_;
      if (pos_ >= s_.size() || !is_digit(s_[pos_])) {
        return fail(pos_, "a digit after '.'", describe_at(pos_));
      }
      while (pos_ < s_.size() && is_digit(s_[pos_])) {
        if (!nonzero) {
          --lead;
          nonzero = s_[pos_] != '0';
        }
        ++pos_;
      }
    }
    long long exponent = 0;
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      ++pos_;
      bool negative = false;
      if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) negative = s_[pos_++] == '-';
      if (pos_ >= s_.size() || !is_digit(s_[pos_])) {
        return fail(pos_, "a digit in the exponent", describe_at(pos_));
      }
      while (pos_ < s_.size() && is_digit(s_[pos_])) {
        if (exponent < 1'000'000'000) exponent = exponent * 10 + (s_[pos_] - '0');
        ++pos_;
      }
      if (negative) exponent = -exponent;
    }
    double d = 0;
    const char* first = s_.data() + start;
    const char* last = s_.data() + pos_;
    const auto [ptr, ec] = std::from_chars(first, last, d);
    if (ec == std::errc::result_out_of_range) {
      if (nonzero && lead + exponent > 0) {
        return fail(start, "a number within the range of a double (about ±1.8e308)",
                    quoted(clip(std::string_view(first, pos_ - start), 24)));
      }
      d = s_[start] == '-' ? -0.0 : 0.0;  // underflow: as close as a double gets
    } else if (ec != std::errc() || ptr != last || !std::isfinite(d)) {
      return fail(start, "a number", quoted(clip(std::string_view(first, pos_ - start), 24)));
    }
    out = Value(d);
    return true;
  }

  std::string_view s_;
  std::size_t pos_ = 0;
  ParseError error_;
};

}  // namespace

std::optional<Value> parse(std::string_view text, ParseError* error) {
  return Parser(text).run(error);
}

// ---------------------------------------------------------------------------------------------
// Writer

namespace {

void dump_string(std::string_view s, std::string& out) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += '"';
  std::size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {
      std::uint32_t cp = 0;
      const std::size_t n = utf8_sequence(s, i, &cp);
      if (n == 0) {
        out += "\xEF\xBF\xBD";  // U+FFFD for a byte that is not UTF-8
        ++i;
      } else {
        out.append(s.data() + i, n);
        i += n;
      }
      continue;
    }
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          out += "\\u00";
          out += kHex[c >> 4];
          out += kHex[c & 15];
        } else {
          out += static_cast<char>(c);
        }
    }
    ++i;
  }
  out += '"';
}

void dump_number(double d, std::string& out) {
  if (!std::isfinite(d)) {
    out += "null";
    return;
  }
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, d);
  if (ec != std::errc()) {
    out += "null";  // cannot happen: 32 bytes hold any shortest double
    return;
  }
  out.append(buf, ptr);
}

}  // namespace

void dump_to(const Value& v, std::string& out) {
  switch (v.type()) {
    case Type::kNull:
      out += "null";
      return;
    case Type::kBool:
      out += v.as_bool() ? "true" : "false";
      return;
    case Type::kNumber:
      dump_number(v.as_number(), out);
      return;
    case Type::kString:
      dump_string(v.as_string(), out);
      return;
    case Type::kArray: {
      out += '[';
      bool first = true;
      for (const Value& e : v.as_array()) {
        if (!first) out += ',';
        first = false;
        dump_to(e, out);
      }
      out += ']';
      return;
    }
    case Type::kObject: {
      out += '{';
      bool first = true;
      for (const Member& m : v.as_object()) {
        if (!first) out += ',';
        first = false;
        dump_string(m.first, out);
        out += ':';
        dump_to(m.second, out);
      }
      out += '}';
      return;
    }
  }
}

std::string dump(const Value& v) {
  std::string out;
  dump_to(v, out);
  return out;
}

Value finite_or_null(double v) { return std::isfinite(v) ? Value(v) : Value(); }

}  // namespace jointd::json
