#include "drivers/canopen/emcy.hpp"

#include <cstdio>

#include "drivers/canopen/cob_id.hpp"

namespace jointd::canopen {

DecodeResult decode_emcy(const can::CanFrame& f, EmcyMessage* out) {
  if (f.extended() || f.error() || f.rtr() || (f.id & 0x780) != kEmcyBase || (f.id & 0x7F) == 0)
    return DecodeResult::kWrongId;
  // CiA 301 requires 8 bytes; some devices send fewer trailing bytes. Need code + register.
  if (f.len < 3 || f.len > 8) return DecodeResult::kWrongLength;
  out->node = static_cast<std::uint8_t>(f.id & 0x7F);
  out->error_code = static_cast<std::uint16_t>(f.data[0] | (f.data[1] << 8));
  out->error_register = f.data[2];
  out->manufacturer = {};
  for (std::size_t i = 3; i < f.len; ++i) out->manufacturer[i - 3] = f.data[i];
  out->timestamp_ns = f.timestamp_ns;
  return DecodeResult::kOk;
}

can::CanFrame make_emcy(std::uint8_t node, std::uint16_t code, std::uint8_t error_register,
                        std::array<std::uint8_t, 5> manufacturer, std::int64_t now_ns) {
  std::uint8_t b[8] = {static_cast<std::uint8_t>(code), static_cast<std::uint8_t>(code >> 8),
                       error_register};
  for (int i = 0; i < 5; ++i) b[3 + i] = manufacturer[static_cast<std::size_t>(i)];
  return can::make_frame(kEmcyBase + node, b, now_ns);
}

std::string_view emcy_code_text(std::uint16_t code) {
  switch (code) {
    case 0x0000:
      return "error reset or no error";
    case 0x1000:
      return "generic error";
    case 0x2110:
      return "short circuit/earth leakage (input)";
    case 0x2120:
      return "earth leakage (input)";
    case 0x2214:
      return "over-current (device input side)";
    case 0x2220:
      return "continuous over-current (device input side)";
    case 0x2310:
      return "continuous over-current";
    case 0x2311:
      return "continuous over-current no. 1";
    case 0x2320:
      return "short circuit/earth leakage (motor side)";
    case 0x2330:
      return "earth leakage (motor side)";
    case 0x3110:
      return "mains over-voltage";
    case 0x3120:
      return "mains under-voltage";
    case 0x3130:
      return "phase failure";
    case 0x3210:
      return "DC-link over-voltage";
    case 0x3220:
      return "DC-link under-voltage";
    case 0x3230:
      return "load error";
    case 0x4110:
      return "excess ambient temperature";
    case 0x4210:
      return "excess temperature device";
    case 0x4310:
      return "excess temperature drive";
    case 0x4410:
      return "excess temperature supply";
    case 0x5112:
      return "supply low voltage (U2, +24 V)";
    case 0x5113:
      return "supply low voltage (U3, +5 V)";
    case 0x5210:
      return "measurement circuit";
    case 0x5441:
      return "safe torque off input (vendor-typical)";
    case 0x5442:
      return "enable input (vendor-typical)";
    case 0x5530:
      return "data storage (EEPROM)";
    case 0x6010:
      return "software reset (watchdog)";
    case 0x6100:
      return "internal software";
    case 0x6200:
      return "user software";
    case 0x6320:
      return "parameter error";
    case 0x7110:
      return "brake chopper";
    case 0x7120:
      return "motor";
    case 0x7121:
      return "motor blocked";
    case 0x7300:
      return "sensor";
    case 0x7305:
      return "incremental sensor 1 fault (encoder)";
    case 0x7310:
      return "speed";
    case 0x7320:
      return "position";
    case 0x8110:
      return "CAN overrun (objects lost)";
    case 0x8120:
      return "CAN in error passive mode";
    case 0x8130:
      return "life guard error or heartbeat error";
    case 0x8140:
      return "recovered from bus off";
    case 0x8141:
      return "bus off occurred";
    case 0x8150:
      return "CAN-ID collision";
    case 0x8210:
      return "PDO not processed due to length error";
    case 0x8220:
      return "PDO length exceeded";
    case 0x8240:
      return "unexpected SYNC data length";
    case 0x8250:
      return "RPDO timeout";
    case 0x8311:
      return "excess torque";
    case 0x8400:
      return "velocity speed controller (deviation)";
    case 0x8611:
      return "following error";
    case 0x8612:
      return "reference limit";
    case 0x9000:
      return "external error";
    default:
      break;
  }
  return to_string(emcy_class(code));
}

EmcyClass emcy_class(std::uint16_t code) {
  const unsigned high = code >> 8;
  switch (high >> 4) {
    case 0x0:
      return high == 0 ? EmcyClass::kNoError : EmcyClass::kReserved;
    case 0x1:
      return EmcyClass::kGeneric;
    case 0x2:
      return EmcyClass::kCurrent;
    case 0x3:
      return EmcyClass::kVoltage;
    case 0x4:
      return EmcyClass::kTemperature;
    case 0x5:
      return EmcyClass::kDeviceHardware;
    case 0x6:
      return EmcyClass::kDeviceSoftware;
    case 0x7:
      return EmcyClass::kAdditionalModules;
    case 0x8:
      if (high == 0x81) return EmcyClass::kCommunication;
      if (high == 0x82) return EmcyClass::kProtocol;
      return EmcyClass::kMonitoring;
    case 0x9:
      return EmcyClass::kExternal;
    case 0xF:
      if (high == 0xF0) return EmcyClass::kAdditionalFunctions;
      if (high == 0xFF) return EmcyClass::kDeviceSpecific;
      return EmcyClass::kReserved;
    default:
      return EmcyClass::kReserved;
  }
}

std::string_view to_string(EmcyClass c) {
  switch (c) {
    case EmcyClass::kNoError:
      return "error reset or no error (0x00xx)";
    case EmcyClass::kGeneric:
      return "generic error (0x1xxx)";
    case EmcyClass::kCurrent:
      return "current (0x2xxx)";
    case EmcyClass::kVoltage:
      return "voltage (0x3xxx)";
    case EmcyClass::kTemperature:
      return "temperature (0x4xxx)";
    case EmcyClass::kDeviceHardware:
      return "device hardware (0x5xxx)";
    case EmcyClass::kDeviceSoftware:
      return "device software (0x6xxx)";
    case EmcyClass::kAdditionalModules:
      return "additional modules (0x7xxx)";
    case EmcyClass::kMonitoring:
      return "monitoring (0x8xxx)";
    case EmcyClass::kCommunication:
      return "communication (0x81xx)";
    case EmcyClass::kProtocol:
      return "protocol error (0x82xx)";
    case EmcyClass::kExternal:
      return "external error (0x9xxx)";
    case EmcyClass::kAdditionalFunctions:
      return "additional functions (0xF0xx)";
    case EmcyClass::kDeviceSpecific:
      return "device specific (0xFFxx)";
    case EmcyClass::kReserved:
      break;
  }
  return "unknown error code";
}

bool emcy_active_after(bool active_before, const EmcyMessage& m) {
  if (m.is_reset() || m.error_register == 0) return false;
  if (m.error_code == kEmcyRecoveredFromBusOff) return active_before;
  return true;
}

std::string error_register_text(std::uint8_t reg) {
  static constexpr const char* kBits[8] = {"generic",     "current",       "voltage",
                                           "temperature", "communication", "device profile",
                                           "reserved",    "manufacturer"};
  std::string s;
  for (int i = 0; i < 8; ++i) {
    if (reg & (1 << i)) {
      if (!s.empty()) s += ", ";
      s += kBits[i];
    }
  }
  return s.empty() ? "none" : s;
}

std::string describe(const EmcyMessage& m) {
  char head[64];
  std::snprintf(head, sizeof head, "node %u EMCY 0x%04X ", m.node, m.error_code);
  std::string s = head;
  s += emcy_code_text(m.error_code);
  std::snprintf(head, sizeof head, "; register 0x%02X (", m.error_register);
  s += head;
  s += error_register_text(m.error_register);
  std::snprintf(head, sizeof head, "); manufacturer %02X %02X %02X %02X %02X", m.manufacturer[0],
                m.manufacturer[1], m.manufacturer[2], m.manufacturer[3], m.manufacturer[4]);
  s += head;
  return s;
}

}  // namespace jointd::canopen
