#include "tools/json.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <iterator>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

namespace jointd::json {

namespace {

// An input iterator over the text that remembers how far the parser has read, so a refusal the
// handler makes (a duplicate key, too deep) can say where: nlohmann's SAX events carry no
// position, only its own parse errors do.
class Cursor {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  Cursor(const char* p, const char** read_to) : p_(p), read_to_(read_to) {}
  reference operator*() const { return *p_; }
  Cursor& operator++() {
    *read_to_ = ++p_;
    return *this;
  }
  Cursor operator++(int) {
    Cursor before = *this;
    ++*this;
    return before;
  }
  bool operator==(const Cursor& o) const { return p_ == o.p_; }

 private:
  const char* p_;
  const char** read_to_;
};

// Builds the value from nlohmann's SAX events, refusing duplicate keys and deep nesting.
class StrictReader final : public nlohmann::json_sax<Value> {
 public:
  StrictReader(std::string_view text, const char** read_to) : text_(text), read_to_(read_to) {}

  bool null() override { return add(Value(nullptr)); }
  bool boolean(bool b) override { return add(Value(b)); }
  bool number_integer(number_integer_t v) override { return add(Value(v)); }
  bool number_unsigned(number_unsigned_t v) override { return add(Value(v)); }
  bool number_float(number_float_t v, const string_t&) override { return add(Value(v)); }
  bool string(string_t& s) override { return add(Value(std::move(s))); }
  bool binary(binary_t&) override { return refuse(offset() - 1, "binary values are not JSON"); }

  bool start_object(std::size_t) override { return open(Value::object()); }
  bool key(string_t& k) override {
    if (!keys_.back().insert(k).second)
      return refuse(key_start(), "a second key " + dump(Value(k)) + " in one object (keys must be unique)");
    key_ = std::move(k);
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(Value::array()); }
  bool end_array() override { return close(); }

  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    // position counts the bytes read, the offending one (or the end of input) last.
    const std::size_t at = position > 0 ? position - 1 : 0;
    const std::string_view what = ex.what();
    if (what.find("invalid literal") != std::string_view::npos) {
      const std::size_t start = word_start(at);
      constexpr std::string_view kExpected = "; expected ";  // e.g. "end of input" after a value
      const std::size_t expected = what.rfind(kExpected);
      const std::string wanted = expected == std::string_view::npos
                                     ? "a JSON value"
                                     : std::string(what.substr(expected + kExpected.size()));
      return refuse(start, "expected " + wanted + ", found '" + word_at(start) + "'");
    }
    return refuse(at, syntax_reason(what));
  }

  Value& result() { return root_; }
  std::size_t error_offset() const { return error_offset_; }
  const std::string& reason() const { return reason_; }

 private:
  std::size_t offset() const { return static_cast<std::size_t>(*read_to_ - text_.data()); }

  // The key's opening quote: the parser has just read its closing one.
  std::size_t key_start() const {
    std::size_t i = offset() - 1;
    while (i > 0) {
      --i;
      if (text_[i] != '"') continue;
      std::size_t backslashes = 0;
      while (i > backslashes && text_[i - 1 - backslashes] == '\\') ++backslashes;
      if (backslashes % 2 == 0) break;
    }
    return i;
  }

  // The word (a bare literal: not, NaN, 1.5e) the offending byte belongs to: nlohmann's "last
  // read" holds whatever its lexer buffered since the last token, e.g. "5,N" for "5,NaN".
  static bool word_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '+' ||
           c == '-';
  }
  std::size_t word_start(std::size_t at) const {
    if (at >= text_.size()) return at;
    while (at > 0 && word_char(text_[at - 1])) --at;
    return at;
  }
  std::string word_at(std::size_t start) const {
    std::size_t end = start;
    while (end < text_.size() && word_char(text_[end]) && end - start < 20) ++end;
    return end > start ? std::string(text_.substr(start, end - start))
                       : std::string(text_.substr(start, start < text_.size() ? 1 : 0));
  }

  // nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error
  // while parsing object key - unexpected end of input; expected string literal" as
  // "unexpected end of input; expected string literal (in an object key)": the place is ours
  // (its column counts bytes, ours characters).
  static std::string syntax_reason(std::string_view what) {
    if (const std::size_t at = what.find("] "); what.starts_with("[json.exception."))
      what.remove_prefix(at + 2);
    if (const std::size_t at = what.find(": "); what.starts_with("parse error"))
      what.remove_prefix(at + 2);
    constexpr std::string_view kSyntax = "syntax error while parsing ";
    constexpr std::string_view kDash = " - ";  // between the place and the reason
    const std::size_t dash = what.find(kDash);
    if (!what.starts_with(kSyntax) || dash == std::string_view::npos) return std::string(what);
    const std::string_view context = what.substr(kSyntax.size(), dash - kSyntax.size());
    const std::string article =
        context.starts_with("object") || context.starts_with("array") ? "an " : "a ";
    return std::string(what.substr(dash + kDash.size())) + " (in " + article +
           std::string(context) + ")";
  }

  bool refuse(std::size_t at, std::string why) {
    error_offset_ = at;
    reason_ = std::move(why);
    return false;
  }

  // Places v in the innermost open array or object (or as the root); returns its slot.
  Value* place(Value v) {
    if (open_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Value& parent = *open_.back();
    if (parent.is_array()) {
      parent.push_back(std::move(v));
      return &parent.back();
    }
    Value& slot = parent[key_];
    slot = std::move(v);
    return &slot;
  }
  bool add(Value v) {
    place(std::move(v));
    return true;
  }
  bool open(Value container) {
    if (open_.size() >= static_cast<std::size_t>(kMaxDepth))
      return refuse(offset() - 1, "nesting deeper than " + std::to_string(kMaxDepth) +
                                      " arrays/objects");
    const bool object = container.is_object();
    open_.push_back(place(std::move(container)));
    if (object) keys_.emplace_back();
    return true;
  }
  bool close() {
    if (open_.back()->is_object()) keys_.pop_back();
    open_.pop_back();
    return true;
  }

  std::string_view text_;
  const char** read_to_;
  Value root_;
  std::vector<Value*> open_;  // the open arrays and objects, innermost last
  std::vector<std::unordered_set<std::string>> keys_;  // of each open object, innermost last
  std::string key_;
  std::size_t error_offset_ = 0;
  std::string reason_;
};

void locate(std::string_view text, std::size_t offset, ParseError& e) {
  e.offset = offset;
  e.line = 1;
  e.column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++e.line;
      e.column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++e.column;  // a character's first byte (continuation bytes are not characters)
    }
  }
}

}  // namespace

std::string ParseError::message() const {
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + reason;
}

std::optional<Value> parse(std::string_view text, ParseError* error) {
  if (text.starts_with("\xEF\xBB\xBF")) {
    if (error != nullptr) {
      locate(text, 0, *error);
      error->reason = "a UTF-8 byte order mark (not allowed in JSON text)";
    }
    return std::nullopt;
  }
  const char* read_to = text.data();
  StrictReader reader(text, &read_to);
  if (Value::sax_parse(Cursor(text.data(), &read_to), Cursor(text.data() + text.size(), &read_to),
                       &reader, Value::input_format_t::json, /*strict=*/true))
    return std::move(reader.result());
  if (error != nullptr) {
    locate(text, reader.error_offset(), *error);
    error->reason = reader.reason();
  }
  return std::nullopt;
}

namespace {

// A double with an integral value prints as an integer ("15", not nlohmann's "15.0"), as
// jointctl always has: scripts compare the text. Only where it reads back to the same double.
bool has_integral_double(const Value& v) {
  if (v.is_number_float()) {
    const double d = v.get<double>();
    return std::isfinite(d) && d == std::floor(d) && std::abs(d) <= 9007199254740992.0 &&
           !(d == 0.0 && std::signbit(d));
  }
  if (v.is_structured())
    for (const Value& e : v) if (has_integral_double(e)) return true;
  return false;
}

void integral_doubles_as_integers(Value& v) {
  if (v.is_number_float()) {
    if (has_integral_double(v)) v = static_cast<std::int64_t>(v.get<double>());
    return;
  }
  if (v.is_structured())
    for (Value& e : v) integral_doubles_as_integers(e);
}

}  // namespace

std::string dump(const Value& value) {
  if (!has_integral_double(value)) return value.dump(-1, ' ', false, Value::error_handler_t::replace);
  Value copy = value;
  integral_doubles_as_integers(copy);
  return copy.dump(-1, ' ', false, Value::error_handler_t::replace);
}

Value finite_or_null(double v) {
  return std::isfinite(v) ? Value(v) : Value(nullptr);
}

const Value* find(const Value& obj, std::string_view key) {
  if (!obj.is_object()) return nullptr;
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

std::string describe(const Value& v) {
  switch (v.type()) {
    case Value::value_t::null:
      return "null";
    case Value::value_t::string: {
      std::string_view s = v.get_ref<const std::string&>();
      std::string shown(s.substr(0, 40));
      if (s.size() > 40) {
        // Cut at a character boundary.
        while (!shown.empty() && (static_cast<unsigned char>(s[shown.size()]) & 0xC0) == 0x80)
          shown.pop_back();
        shown += "...";
      }
      return "a string " + dump(Value(shown));
    }
    case Value::value_t::array: {
      const std::size_t n = v.size();
      if (n == 0) return "an empty array";
      return "an array of " + std::to_string(n) + (n == 1 ? " element" : " elements");
    }
    case Value::value_t::object:
      return "an object";
    case Value::value_t::number_float: {
      // As a person writes it in a sentence ("300", "1e+05"): the shortest form that reads back.
      char b[32];
      const auto [end, ec] = std::to_chars(b, b + sizeof b, v.get<double>());
      return ec == std::errc() ? std::string(b, end) : dump(v);
    }
    default:
      return dump(v);  // true, false, an integer
  }
}

}  // namespace jointd::json
