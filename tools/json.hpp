// JSON values for jointctl's JSON Lines I/O: nlohmann::ordered_json (Debian nlohmann-json3-dev),
// object members in insertion order, read by a strict parser and written compact.
//
// parse() is nlohmann's RFC 8259 parser in strict mode (exactly one JSON text; no NaN, Infinity,
// leading '+' or zeros, "1.", trailing commas or characters, raw control characters, bad escapes,
// lone surrogates, invalid UTF-8; numbers that overflow a double) with three refusals of ours:
//   * duplicate keys in one object. RFC 8259 only says keys SHOULD be unique; an operator tool
//     must not silently pick one of two "q"s;
//   * a UTF-8 byte order mark (RFC 8259 §8.1: not in JSON text; nlohmann skips it);
//   * nesting deeper than kMaxDepth arrays/objects.
// Every refusal says where: the byte offset, line and column (in characters, 1-based).
//
// dump(): compact, integers as integers (a stamp in ns prints all its digits), doubles in the
// shortest form that reads back to the same double (an integral one as an integer: "15"), NaN/±inf as null (JSON has neither), invalid
// UTF-8 in a string as U+FFFD, so the output is always valid JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace jointd::json {

using Value = nlohmann::ordered_json;

inline constexpr int kMaxDepth = 64;

struct ParseError {
  std::size_t offset = 0;  // 0-based byte offset into the text
  std::size_t line = 1;    // 1-based
  std::size_t column = 1;  // 1-based, in characters (UTF-8 code points) from the line start
  std::string reason;      // e.g. "syntax error while parsing value - invalid literal; ..."

  // "line 1, column 7: <reason>"
  std::string message() const;
};

// Parses exactly one JSON text. On failure returns nullopt and, if error is not null, fills it.
std::optional<Value> parse(std::string_view text, ParseError* error = nullptr);

// Compact JSON text (see the notes at the top).
std::string dump(const Value& value);

// A number, or null for ±∞ / NaN (JSON has neither: "no limit", "rigid").
Value finite_or_null(double v);

// The member at key of an object; nullptr if absent or if obj is not an object.
const Value* find(const Value& obj, std::string_view key);

// Short description of a value for messages: "null", "true", "3.5", "300", "1e+05" (a number as
// written in a sentence, not "300.0"), "a string \"abc\"", "an array of 5 elements", "an object".
std::string describe(const Value& value);

}  // namespace jointd::json
