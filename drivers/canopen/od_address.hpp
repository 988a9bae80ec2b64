// How a CANopen object address "INDEX[:SUB]" is read, by jointctl and in the robot file's raw PDO
// entries (docs/can-drivers.md, Commissioning).
// One rule, the way CiA documents, EDS files and candump write them:
//   * INDEX is hexadecimal, always: four hex digits (1018, 607A) or 0x and 1..4 hex digits
//     (0x1018, 0x607a). Any other form is refused, never guessed: a decimal-looking index of
//     another length ("24641", "4") cannot be a four-digit hex index, so the error gives both
//     readings (decimal 24641 would be 0x6041).
//   * SUB is decimal (4, 10) or hexadecimal with 0x (0x04, 0x0A); 0..255. A sub-index with hex
//     letters but no 0x ("0A") is refused with the 0x spelling as the hint.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace jointd::canopen {

struct OdAddress {
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
};

// nullopt with *error naming the text and saying which part is wrong and how to write it.
std::optional<OdAddress> parse_od_address(std::string_view text, std::string* error);

}  // namespace jointd::canopen
