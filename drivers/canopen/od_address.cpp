#include "drivers/canopen/od_address.hpp"

#include <charconv>
#include <cstdio>

namespace jointd::canopen {

namespace {

bool all_of(std::string_view s, std::string_view set) {
  return !s.empty() && s.find_first_not_of(set) == std::string_view::npos;
}

constexpr std::string_view kHex = "0123456789abcdefABCDEF", kDec = "0123456789";

unsigned long read(std::string_view s, int base) {
  unsigned long v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v, base);
  return v;
}

bool has_0x(std::string_view s) { return s.size() >= 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X'); }

}  // namespace

std::optional<OdAddress> parse_od_address(std::string_view text, std::string* error) {
  const std::string what = "object '" + std::string(text) + "'";
  auto fail = [&](const std::string& why) -> std::optional<OdAddress> {
    if (error)
      *error = what + ": " + why +
               " (INDEX[:SUB]: index in hex, 1018 or 0x1018; sub decimal or 0x: 4 or 0x04)";
    return std::nullopt;
  };
  const std::size_t colon = text.find(':');
  const std::string_view index_s = text.substr(0, colon);
  OdAddress out;
  if (has_0x(index_s)) {
    const std::string_view digits = index_s.substr(2);
    if (!all_of(digits, kHex) || digits.size() > 4)
      return fail("index '" + std::string(index_s) + "' is not 0x and 1 to 4 hex digits");
    out.index = static_cast<std::uint16_t>(read(digits, 16));
  } else if (index_s.size() == 4 && all_of(index_s, kHex)) {
    out.index = static_cast<std::uint16_t>(read(index_s, 16));
  } else if (all_of(index_s, kDec)) {
    const unsigned long dec = index_s.size() <= 5 ? read(index_s, 10) : 0x10000;
    char hint[96];
    if (dec <= 0xFFFF)
      std::snprintf(hint, sizeof hint, "; if %s was meant as decimal, that is 0x%04lX",
                    std::string(index_s).c_str(), dec);
    else
      hint[0] = '\0';
    return fail("index '" + std::string(index_s) +
                "' is not 4 hex digits: indices are always hex, never decimal" + hint);
  } else {
    return fail("index '" + std::string(index_s) + "' is not 4 hex digits or 0x and 1 to 4");
  }
  if (colon == std::string_view::npos) return out;
  const std::string_view sub_s = text.substr(colon + 1);
  unsigned long sub = 0x100;
  if (has_0x(sub_s) && all_of(sub_s.substr(2), kHex) && sub_s.size() <= 4)
    sub = read(sub_s.substr(2), 16);
  else if (all_of(sub_s, kDec) && sub_s.size() <= 3)
    sub = read(sub_s, 10);
  else if (all_of(sub_s, kHex) && sub_s.size() <= 2)
    return fail("sub-index '" + std::string(sub_s) + "' has hex digits: write 0x" +
                std::string(sub_s) + " (without 0x a sub-index is decimal)");
  if (sub > 0xFF) return fail("sub-index '" + std::string(sub_s) + "' is not 0..255 (0x00..0xFF)");
  out.sub = static_cast<std::uint8_t>(sub);
  return out;
}

}  // namespace jointd::canopen
