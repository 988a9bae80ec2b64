#include "drivers/canopen/od_address.hpp"

#include <gtest/gtest.h>

namespace jointd::canopen {
namespace {

OdAddress ok(std::string_view s) {
  std::string e;
  const auto a = parse_od_address(s, &e);
  EXPECT_TRUE(a) << s << ": " << e;
  return a.value_or(OdAddress{});
}

std::string refused(std::string_view s) {
  std::string e;
  EXPECT_FALSE(parse_od_address(s, &e)) << s << " was accepted";
  return e;
}

TEST(OdAddress, IndexIsHexWithOrWithout0xSubDecimalOrHex) {
  for (const char* s : {"1018:4", "0x1018:4", "0X1018:0x04", "1018:0x4", "0x1018:04"}) {
    const OdAddress a = ok(s);
    EXPECT_EQ(a.index, 0x1018) << s;
    EXPECT_EQ(a.sub, 4) << s;
  }
  EXPECT_EQ(ok("607A").index, 0x607A);
  EXPECT_EQ(ok("607a:0").index, 0x607A);
  EXPECT_EQ(ok("6041").sub, 0);
  EXPECT_EQ(ok("0x6").index, 0x6);
  EXPECT_EQ(ok("1A00:10").sub, 10) << "a sub-index without 0x is decimal";
  EXPECT_EQ(ok("1A00:0x10").sub, 16);
  EXPECT_EQ(ok("1003:255").sub, 255);
  EXPECT_EQ(ok("0xFFFF:0xFF").index, 0xFFFF);
}

TEST(OdAddress, DecimalLookingIndicesAreRefusedWithBothReadings) {
  // 0x6041 written in decimal: five digits cannot be a hex index.
  const std::string e = refused("24641:0");
  EXPECT_NE(e.find("object '24641:0'"), std::string::npos) << e;
  EXPECT_NE(e.find("indices are always hex"), std::string::npos) << e;
  EXPECT_NE(e.find("that is 0x6041"), std::string::npos) << e;
  EXPECT_NE(refused("4").find("that is 0x0004"), std::string::npos);
  EXPECT_NE(refused("100:1").find("that is 0x0064"), std::string::npos);
  EXPECT_EQ(refused("99999").find("that is"), std::string::npos) << "no 16-bit reading to offer";
}

TEST(OdAddress, MalformedPartsAreNamed) {
  EXPECT_NE(refused("607:0").find("index '607'"), std::string::npos);
  EXPECT_NE(refused("0x10180").find("index '0x10180'"), std::string::npos);
  EXPECT_NE(refused("0x:1").find("index '0x'"), std::string::npos);
  EXPECT_NE(refused("x1018").find("index 'x1018'"), std::string::npos);
  EXPECT_NE(refused("").find("index ''"), std::string::npos);
  EXPECT_NE(refused("1018:0A").find("write 0x0A"), std::string::npos);
  EXPECT_NE(refused("1018:256").find("not 0..255"), std::string::npos);
  EXPECT_NE(refused("1018:0x100").find("not 0..255"), std::string::npos);
  EXPECT_NE(refused("1018:").find("sub-index ''"), std::string::npos);
  EXPECT_NE(refused("1018:-1").find("sub-index '-1'"), std::string::npos);
  EXPECT_NE(refused("1018:4:1").find("sub-index '4:1'"), std::string::npos);
}

}  // namespace
}  // namespace jointd::canopen
