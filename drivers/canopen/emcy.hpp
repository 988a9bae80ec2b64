// EMCY consumer side (CiA 301 7.2.7): 0x080 + node, 8 bytes: error code (u16 LE), error register
// (0x1001), 5 manufacturer-specific bytes. Decoded to text for the codes CiA 301/402 define.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "drivers/can/can_frame.hpp"
#include "drivers/canopen/heartbeat.hpp"  // DecodeResult

namespace jointd::canopen {

struct EmcyMessage {
  std::uint8_t node = 0;
  std::uint16_t error_code = 0;
  std::uint8_t error_register = 0;
  std::array<std::uint8_t, 5> manufacturer{};
  std::int64_t timestamp_ns = 0;
  bool is_reset() const { return error_code == 0x0000; }  // "error reset / no error"
};

// CiA 301 EMCY code classes, from the code's high byte (table 21).
enum class EmcyClass : std::uint8_t {
  kNoError,              // 0x00xx error reset / no error
  kGeneric,              // 0x1xxx
  kCurrent,              // 0x2xxx
  kVoltage,              // 0x3xxx
  kTemperature,          // 0x4xxx
  kDeviceHardware,       // 0x5xxx
  kDeviceSoftware,       // 0x6xxx
  kAdditionalModules,    // 0x7xxx
  kMonitoring,           // 0x8xxx other than 0x81xx, 0x82xx
  kCommunication,        // 0x81xx
  kProtocol,             // 0x82xx
  kExternal,             // 0x9xxx
  kAdditionalFunctions,  // 0xF0xx
  kDeviceSpecific,       // 0xFFxx
  kReserved,             // anything else (0x01xx..0x0Fxx, 0xAxxx..0xExxx, 0xF1xx..0xFExx)
};
EmcyClass emcy_class(std::uint16_t code);
// "voltage (0x3xxx)", "communication (0x81xx)", ...
std::string_view to_string(EmcyClass c);

// 0x8140 "recovered from bus off": the node is back, nothing new is wrong.
inline constexpr std::uint16_t kEmcyRecoveredFromBusOff = 0x8140;
// Whether a node has an active emergency after EMCY m, given whether it had one before:
// code 0x0000 (error reset) or error register 0 (no error any more) clears it; the
// informational 0x8140 leaves it as it was; any other EMCY makes it active.
bool emcy_active_after(bool active_before, const EmcyMessage& m);

DecodeResult decode_emcy(const can::CanFrame& f, EmcyMessage* out);
can::CanFrame make_emcy(std::uint8_t node, std::uint16_t code, std::uint8_t error_register,
                        std::array<std::uint8_t, 5> manufacturer = {}, std::int64_t now_ns = 0);

// Text for a known code, else the class it belongs to (e.g. "voltage (0x3xxx)").
std::string_view emcy_code_text(std::uint16_t code);
// Names of the set bits of the error register 0x1001, comma-separated ("current, temperature").
std::string error_register_text(std::uint8_t reg);
// One line: "node 3 EMCY 0x2310 continuous over-current; register 0x03 (generic, current);
// manufacturer 01 02 03 04 05".
std::string describe(const EmcyMessage& m);

}  // namespace jointd::canopen
