#include "drivers/canopen/emcy.hpp"

#include <gtest/gtest.h>

namespace jointd::canopen {
namespace {

TEST(Emcy, DecodesCodeRegisterAndManufacturerBytes) {
  const can::CanFrame f = make_emcy(3, 0x2310, 0x03, {1, 2, 3, 4, 5}, 99);
  EXPECT_EQ(f.id, 0x083u);
  EmcyMessage m;
  ASSERT_EQ(decode_emcy(f, &m), DecodeResult::kOk);
  EXPECT_EQ(m.node, 3);
  EXPECT_EQ(m.error_code, 0x2310);
  EXPECT_EQ(m.error_register, 0x03);
  EXPECT_EQ(m.manufacturer[4], 5);
  EXPECT_EQ(m.timestamp_ns, 99);
  EXPECT_EQ(describe(m),
            "node 3 EMCY 0x2310 continuous over-current; register 0x03 (generic, current); "
            "manufacturer 01 02 03 04 05");
}

TEST(Emcy, KnownCodesAndClasses) {
  EXPECT_EQ(emcy_code_text(0x3210), "DC-link over-voltage");
  EXPECT_EQ(emcy_code_text(0x8130), "life guard error or heartbeat error");
  EXPECT_EQ(emcy_code_text(0x8611), "following error");
  EXPECT_EQ(emcy_code_text(0x4399), "temperature (0x4xxx)");
  EXPECT_EQ(emcy_code_text(0xFF42), "device specific (0xFFxx)");
  EXPECT_EQ(error_register_text(0), "none");
  EXPECT_EQ(error_register_text(0x91), "generic, communication, manufacturer");
}

TEST(Emcy, ClassFromTheHighByte) {
  struct Case {
    std::uint16_t code;
    EmcyClass c;
  };
  const Case cases[] = {
      {0x0000, EmcyClass::kNoError},
      {0x00FF, EmcyClass::kNoError},
      {0x0100, EmcyClass::kReserved},
      {0x1000, EmcyClass::kGeneric},
      {0x2310, EmcyClass::kCurrent},
      {0x3210, EmcyClass::kVoltage},
      {0x4310, EmcyClass::kTemperature},
      {0x5441, EmcyClass::kDeviceHardware},
      {0x6100, EmcyClass::kDeviceSoftware},
      {0x7305, EmcyClass::kAdditionalModules},
      {0x8000, EmcyClass::kMonitoring},
      {0x8611, EmcyClass::kMonitoring},
      {0x8130, EmcyClass::kCommunication},
      {0x8140, EmcyClass::kCommunication},
      {0x81FF, EmcyClass::kCommunication},
      {0x8210, EmcyClass::kProtocol},
      {0x9000, EmcyClass::kExternal},
      {0xA000, EmcyClass::kReserved},
      {0xF001, EmcyClass::kAdditionalFunctions},
      {0xF100, EmcyClass::kReserved},
      {0xFE00, EmcyClass::kReserved},
      {0xFF00, EmcyClass::kDeviceSpecific},
      {0xFFFF, EmcyClass::kDeviceSpecific},
  };
  for (const Case& c : cases)
    EXPECT_EQ(emcy_class(c.code), c.c)
        << std::hex << c.code << " " << to_string(emcy_class(c.code));
  EXPECT_EQ(to_string(EmcyClass::kCommunication), "communication (0x81xx)");
  EXPECT_EQ(to_string(EmcyClass::kProtocol), "protocol error (0x82xx)");
  EXPECT_EQ(to_string(EmcyClass::kReserved), "unknown error code");
  // Codes without their own text are named by their class.
  EXPECT_EQ(emcy_code_text(0x8199), "communication (0x81xx)");
  EXPECT_EQ(emcy_code_text(0x8699), "monitoring (0x8xxx)");
}

TEST(Emcy, ActiveEmergencyFollowsCodeAndErrorRegister) {
  auto m = [](std::uint16_t code, std::uint8_t reg) {
    EmcyMessage e;
    e.error_code = code;
    e.error_register = reg;
    return e;
  };
  EXPECT_TRUE(emcy_active_after(false, m(0x2310, 0x03)));
  EXPECT_FALSE(emcy_active_after(true, m(0x0000, 0x00))) << "error reset";
  EXPECT_FALSE(emcy_active_after(true, m(0x0000, 0x01))) << "code 0 is no error, whatever else";
  EXPECT_FALSE(emcy_active_after(true, m(0x2310, 0x00))) << "register 0: nothing active any more";
  // Recovered from bus off: informational; clears with register 0, else keeps what was.
  EXPECT_FALSE(emcy_active_after(false, m(0x8140, 0x11)));
  EXPECT_TRUE(emcy_active_after(true, m(0x8140, 0x03)));
  EXPECT_FALSE(emcy_active_after(true, m(0x8140, 0x00)));
  EXPECT_TRUE(emcy_active_after(false, m(0x8130, 0x11)));
}

TEST(Emcy, RejectsMalformed) {
  EmcyMessage m;
  can::CanFrame f = make_emcy(3, 0x1000, 1);
  f.len = 2;
  EXPECT_EQ(decode_emcy(f, &m), DecodeResult::kWrongLength);
  EXPECT_EQ(decode_emcy(can::make_frame(0x080, {}), &m), DecodeResult::kWrongId) << "that is SYNC";
  EXPECT_EQ(decode_emcy(can::make_frame(0x183, {}), &m), DecodeResult::kWrongId);
  f = make_emcy(3, 0x1000, 1);
  f.len = 3;
  ASSERT_EQ(decode_emcy(f, &m), DecodeResult::kOk) << "short manufacturer part tolerated";
  EXPECT_EQ(m.manufacturer[0], 0);
}

}  // namespace
}  // namespace jointd::canopen
