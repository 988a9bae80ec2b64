// libFuzzer: our strict reader around nlohmann's parser (duplicate keys, depth, the byte order
// mark, where an error is): any input either parses, and then dump -> parse gives the same value
// and the same text again, or fails with a well-formed error (offset inside the input, a reason).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "tools/json.hpp"

using jointd::json::dump;
using jointd::json::parse;
using jointd::json::ParseError;
using jointd::json::Value;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ParseError err;
  const std::optional<Value> v = parse(text, &err);
  if (!v) {
    if (err.offset > size || err.reason.empty() || err.line < 1 ||
        err.column < 1 || err.column > err.offset + 1) {
      __builtin_trap();
    }
    // The message goes into {"error": ...} lines: it must survive as a JSON string.
    const std::optional<Value> msg = parse(dump(Value(err.message())));
    if (!msg || !msg->is_string()) __builtin_trap();
    return 0;
  }
  const std::string once = dump(*v);
  const std::optional<Value> again = parse(once, &err);
  if (!again) __builtin_trap();
  if (!(*again == *v)) __builtin_trap();
  if (dump(*again) != once) __builtin_trap();
  return 0;
}
