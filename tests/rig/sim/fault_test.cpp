// --fault strings: what parses, and the errors for what does not.
#include "rig/sim/fault.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace jointd::rig {
namespace {

TEST(ParseFault, EveryKindFromTheIssue) {
  std::string e;
  auto f = parse_fault("drive_fault:node=2:t=1.5:code=0x2310", &e);
  ASSERT_TRUE(f) << e;
  EXPECT_EQ(f->kind, FaultKind::kDriveFault);
  EXPECT_EQ(f->node, 2);
  EXPECT_DOUBLE_EQ(f->t, 1.5);
  EXPECT_EQ(f->code, 0x2310);
  EXPECT_LT(f->duration, 0);
  f = parse_fault("silent:node=3:t=2", &e);
  ASSERT_TRUE(f) << e;
  EXPECT_EQ(f->kind, FaultKind::kSilent);
  f = parse_fault("frame_loss:p=0.01", &e);
  ASSERT_TRUE(f) << e;
  EXPECT_DOUBLE_EQ(f->probability, 0.01);
  f = parse_fault("frame_delay:ms=3", &e);
  ASSERT_TRUE(f) << e;
  EXPECT_DOUBLE_EQ(f->delay_ms, 3);
  f = parse_fault("bus_off:t=1:for=0.5", &e);
  ASSERT_TRUE(f) << e;
  EXPECT_DOUBLE_EQ(f->duration, 0.5);
  f = parse_fault("encoder_jump:node=1:t=1:counts=-1000", &e);
  ASSERT_TRUE(f) << e;
  EXPECT_EQ(f->counts, -1000);
  ASSERT_TRUE(parse_fault("locked_rotor:node=2:t=1", &e)) << e;
  ASSERT_TRUE(parse_fault("valve_saturation:node=4:t=1", &e)) << e;
  EXPECT_EQ(parse_fault("valve_saturation:node=4:t=1", &e)->text, "valve_saturation:node=4:t=1");
  f = parse_fault("reboot:node=2:t=3", &e);
  ASSERT_TRUE(f) << e;
  EXPECT_EQ(f->kind, FaultKind::kReboot);
  EXPECT_EQ(f->node, 2);
  EXPECT_DOUBLE_EQ(f->t, 3);
  EXPECT_DOUBLE_EQ(f->duration, 0) << "a reboot is over when the power is back: at once";
  f = parse_fault("reboot:node=2:t=3:for=0.5", &e);
  ASSERT_TRUE(f) << e;
  EXPECT_DOUBLE_EQ(f->duration, 0.5) << "off for 0.5 s";
}

struct Refused {
  const char* text;
  const char* says;
};
// Each spec is refused with one sentence that starts with the spec and says what is wrong.
void expect_refused(std::initializer_list<Refused> cases) {
  for (const Refused& c : cases) {
    std::string e;
    EXPECT_FALSE(parse_fault(c.text, &e)) << c.text;
    EXPECT_NE(e.find(c.says), std::string::npos) << c.text << " → " << e;
    EXPECT_EQ(e.rfind(std::string("--fault ") + c.text + ": ", 0), 0u) << "names the spec: " << e;
  }
}

TEST(ParseFault, TheValveFaults) {
  std::string e;
  const struct {
    const char* text;
    FaultKind kind;
  } valve[] = {{"supply_loss:node=1:t=2:for=0.5", FaultKind::kSupplyLoss},
               {"valve_stuck:node=2:t=1", FaultKind::kValveStuck},
               {"transducer_failure:node=12", FaultKind::kTransducerFailure}};
  for (const auto& v : valve) {
    const auto f = parse_fault(v.text, &e);
    ASSERT_TRUE(f) << e;
    EXPECT_EQ(f->kind, v.kind);
    EXPECT_EQ(std::string(v.text).rfind(std::string(to_string(v.kind)) + ":", 0), 0u);
  }
  EXPECT_FALSE(parse_fault("supply_loss:t=1", &e));
  EXPECT_EQ(e, "--fault supply_loss:t=1: supply_loss needs node=");
  EXPECT_FALSE(parse_fault("valve_stuck:node=1:p=0.5", &e));
  EXPECT_NE(e.find("valve_stuck takes no key 'p' (keys: for, node, t)"), std::string::npos) << e;
  EXPECT_FALSE(parse_fault("valve_stick:node=1", &e));
  EXPECT_NE(e.find("supply_loss, valve_stuck or transducer_failure)"), std::string::npos) << e;
}

TEST(ParseFault, ErrorsSayWhatWasWrong) {
  expect_refused({
      {"sillent:node=1", "unknown fault 'sillent'"},
      {"silent", "silent needs node="},
      {"silent:node=x", "node=x is not an integer"},
      {"silent:node=1:t=abc", "t=abc is not a number"},
      {"silent:node=1:code=5", "silent takes no key 'code'"},
      {"silent:node=1:node=2", "key 'node' given twice"},
      {"silent:node", "'node' is not key=value"},
      {"encoder_jump:node=1", "encoder_jump needs counts="},
      {"reboot", "reboot needs node="},
      {"reboot:node=1:code=2", "reboot takes no key 'code'"},
  });
}

// Every key of every kind refuses what lies outside its range, in one sentence naming the spec,
// the key, the range and the value.
TEST(ParseFault, OutOfRangeValuesAreRefusedWithSpecKeyRangeAndValue) {
  expect_refused({
      {"frame_delay:ms=1e9", "--fault frame_delay:ms=1e9: ms must be in (0, 1000], got 1e9"},
      {"frame_delay:ms=0", "ms must be in (0, 1000], got 0"},
      {"frame_delay:ms=-3", "ms must be in (0, 1000], got -3"},
      {"frame_delay:ms=inf", "ms must be in (0, 1000], got inf"},
      {"frame_delay:ms=nan", "ms must be in (0, 1000], got nan"},
      {"encoder_jump:node=1:counts=99999999999999",
       "counts must be in [-2147483647, 2147483647] and not 0, got 99999999999999"},
      {"encoder_jump:node=1:counts=-2147483648", "counts must be in"},
      {"encoder_jump:node=1:counts=99999999999999999999999", "got 99999999999999999999999"},
      {"encoder_jump:node=1:counts=0", "and not 0, got 0"},
      {"frame_loss:p=1.5", "p must be in [0, 1] (a probability), got 1.5"},
      {"frame_loss:p=-0.1", "p must be in [0, 1] (a probability), got -0.1"},
      {"silent:node=0", "node must be in [1, 127], got 0"},
      {"silent:node=200", "node must be in [1, 127], got 200"},
      {"locked_rotor:node=128", "node must be in [1, 127], got 128"},
      {"valve_saturation:node=-1", "node must be in [1, 127], got -1"},
      {"reboot:node=0", "node must be in [1, 127], got 0"},
      {"reboot:node=1:t=-3", "t must be in [0, 86400] s, got -3"},
      {"reboot:node=1:for=1e6", "for must be in [0, 86400] s, got 1e6"},
      {"encoder_jump:node=999999999999999999999:counts=5", "node must be in [1, 127]"},
      {"drive_fault:node=1:code=0x10000", "code must be in [0x0001, 0xFFFF] (a 16-bit EMCY"},
      {"drive_fault:node=1:code=0", "code must be in [0x0001, 0xFFFF]"},
      {"silent:node=1:t=-1", "t must be in [0, 86400] s, got -1"},
      {"silent:node=1:t=1e300", "t must be in [0, 86400] s, got 1e300"},
      {"bus_off:t=1:for=1e999", "for must be in [0, 86400] s, got 1e999"},
      {"bus_off:for=-0.5", "for must be in [0, 86400] s, got -0.5"},
  });
}

TEST(ParseFault, RangeEdgesAreAccepted) {
  std::string e;
  auto f = parse_fault("frame_delay:ms=1000", &e);
  ASSERT_TRUE(f) << e;
  EXPECT_DOUBLE_EQ(f->delay_ms, 1000);
  ASSERT_TRUE(parse_fault("frame_loss:p=0", &e)) << e;
  ASSERT_TRUE(parse_fault("frame_loss:p=1", &e)) << e;
  ASSERT_TRUE(parse_fault("silent:node=127:t=86400:for=0", &e)) << e;
  f = parse_fault("encoder_jump:node=1:counts=-2147483647", &e);
  ASSERT_TRUE(f) << e;
  EXPECT_EQ(f->counts, -2147483647);
  f = parse_fault("drive_fault:node=1:code=0xFFFF", &e);
  ASSERT_TRUE(f) << e;
  EXPECT_EQ(f->code, 0xFFFF);
}

}  // namespace
}  // namespace jointd::rig
