// The valve drive over the master's process images: its boot writes against the profile's object
// table, the slots it binds to, the set point by mode and state (no jump on going ACTIVE), the
// feedback in SI, and every refusal of a bad configuration.
#include "drivers/cia408/valve.hpp"

#include <gtest/gtest.h>

#include "drivers/canopen/boot_sequence.hpp"

namespace jointd::cia408 {
namespace {

using canopen::PdoConfig;
using canopen::PdoDirection;
using canopen::PdoEntry;
using canopen::ProcessData;

ValveConfig config(ControlMode mode = ControlMode::kSpoolClosedLoop, double fs = 10000) {
  ValveConfig c;
  c.mode = mode;
  c.scaling = {fs, 100000, 0};
  c.set_point = default_set_point(mode);
  return c;
}

std::uint32_t value_of(const canopen::SdoWrite& w) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < w.data.size(); ++i) v |= std::uint32_t{w.data[i]} << (8 * i);
  return v;
}

TEST(Valve, BootWritesAreTheProfilesObjectsWithTheirTypes) {
  ValveConfig c = config(ControlMode::kSpoolOpenLoop);
  c.hold_spool = -0.25;
  const auto w = valve_boot_writes(c);
  ASSERT_EQ(w.size(), 3u);
  for (const auto& x : w) {
    const ProfileObject* o = find_object(x.index, x.sub);
    ASSERT_NE(o, nullptr) << x.what;
    EXPECT_EQ(x.data.size() * 8, o->bits) << o->name;
    EXPECT_TRUE(o->master_writes) << o->name;
    EXPECT_FALSE(o->pdo) << o->name << ": parameters go by SDO at boot";
  }
  EXPECT_EQ(w[0].index, obj::kDeviceMode);
  EXPECT_EQ(value_of(w[0]), 1u);
  EXPECT_EQ(w[1].index, obj::kControlMode);
  EXPECT_EQ(value_of(w[1]), 1u);
  EXPECT_EQ(w[2].index, obj::kSpoolHoldSetPoint);
  EXPECT_EQ(w[2].sub, 1);
  EXPECT_EQ(static_cast<std::int16_t>(value_of(w[2])), -2500) << "in the configured scale";
  EXPECT_EQ(value_of(valve_boot_writes(config(ControlMode::kAxisPosition))[1]), 9u);

  // On a node: the PDO maps first (the set point entry as 0x63000110), then these.
  canopen::NodeConfig n;
  n.id = 3;
  n.rpdos.push_back({PdoDirection::kRx, 1, 0, 1, {{0x6040, 0, 16, false}, c.set_point}});
  n.extra_writes = w;
  const auto all = canopen::boot_writes(n, 127);
  bool mapped = false;
  for (const auto& x : all) mapped |= x.index == 0x1600 && x.sub == 2 && value_of(x) == 0x63000110u;
  EXPECT_TRUE(mapped);
  EXPECT_EQ(all.back().index, obj::kSpoolHoldSetPoint);
}

TEST(Valve, RefusesWhatCannotBeRight) {
  const auto refused = [](ValveConfig c, const char* words) {
    try {
      valve_boot_writes(c);
      ADD_FAILURE() << "accepted: " << words;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused(config(ControlMode::kSpoolClosedLoop, 0), "spool full scale must be 1..32767");
  refused(config(ControlMode::kSpoolClosedLoop, 40000), "got 40000");
  ValveConfig c = config();
  c.hold_spool = 1.5;
  refused(c, "hold spool must be within -1..1");
  refused(config(ControlMode::kPressureFlow), "control mode 5 (pressure_flow) is not one");
  c = config();
  c.scaling.counts_per_unit = 0;
  refused(c, "counts per unit must be positive");
  c = config(ControlMode::kAxisPosition);
  c.transducer.source = TransducerSource::kNode;
  refused(c, "axis_position mode needs the transducer on the valve");
}

// The master's slots for a valve with RPDO [control word, set point] and TPDO [status word,
// spool actual, position]; an encoder node's for its position value.
struct Images {
  explicit Images(const ValveConfig& c) {
    std::string e;
    canopen::PdoLayout l;
    EXPECT_TRUE(canopen::build_pdo_layout(
        {PdoDirection::kRx, 1, 0, 1, {{0x6040, 0, 16, false}, c.set_point}}, 1, valve, &l, &e))
        << e;
    EXPECT_TRUE(canopen::build_pdo_layout(
        {PdoDirection::kTx,
         1,
         0,
         1,
         {{0x6041, 0, 16, false}, c.spool_actual, {obj::kAxisPositionActual, 1, 32, true}}},
        1, valve, &l, &e))
        << e;
    EXPECT_TRUE(canopen::build_pdo_layout({PdoDirection::kTx, 1, 0, 1, {kEncoderPositionValue}}, 9,
                                          encoder, &l, &e))
        << e;
  }
  canopen::ObjectSlots valve, encoder;
  ProcessData fb, out, enc;
  std::size_t at(std::uint16_t index, std::uint8_t sub = 1) const {
    return static_cast<std::size_t>(valve.find(index, sub));
  }
};

TEST(Valve, SpoolSetPointOnlyWhenActiveAndSaturated) {
  const ValveConfig c = config(ControlMode::kSpoolClosedLoop, 10000);
  Images im(c);
  Valve v(c);
  std::string error;
  ASSERT_TRUE(v.bind(im.valve, nullptr, &error)) << error;
  im.fb[canopen::slot::kStatusword] = sw::for_state(DeviceState::kHold);
  v.write({ValveRequest::kActive, 0.5, 0}, im.fb, im.out);
  EXPECT_EQ(im.out[canopen::slot::kControlword], cw::kActive);
  EXPECT_EQ(im.out[im.at(obj::kSpoolSetPoint)], 0) << "not ACTIVE yet: spool centre";
  im.fb[canopen::slot::kStatusword] = sw::for_state(DeviceState::kActive);
  v.write({ValveRequest::kActive, 0.5, 0}, im.fb, im.out);
  EXPECT_EQ(im.out[im.at(obj::kSpoolSetPoint)], 5000);
  v.write({ValveRequest::kActive, -1.7, 0}, im.fb, im.out);
  EXPECT_EQ(im.out[im.at(obj::kSpoolSetPoint)], -10000) << "full stroke, no more";
  // Feedback: state and detail bits, spool and position in SI.
  im.fb[canopen::slot::kStatusword] = sw::for_state(DeviceState::kActive) | sw::kControlDeviation;
  im.fb[im.at(obj::kSpoolActual)] = -2500;
  im.fb[im.at(obj::kAxisPositionActual)] = -12345;
  const ValveFeedback f = v.read(im.fb);
  EXPECT_EQ(f.state, DeviceState::kActive);
  EXPECT_TRUE(f.control_deviation);
  EXPECT_FALSE(f.limit_touched);
  ASSERT_TRUE(f.has_spool && f.has_position);
  EXPECT_DOUBLE_EQ(f.spool, -0.25);
  EXPECT_DOUBLE_EQ(f.position, -0.12345);
}

// An overlapped spool: the command is sent past the lands, so flow starts with the first bit
// of command, full stroke stays full stroke, and centre stays centre.
TEST(Valve, AnOverlappedSpoolIsCommandedPastItsLands) {
  EXPECT_EQ(overlap_compensated(0.0, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(overlap_compensated(0.01, 0.1), 0.109);
  EXPECT_DOUBLE_EQ(overlap_compensated(-0.5, 0.1), -0.55);
  EXPECT_DOUBLE_EQ(overlap_compensated(1.0, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(overlap_compensated(-3.0, 0.1), -1.0);
  EXPECT_DOUBLE_EQ(overlap_compensated(0.3, 0.0), 0.3) << "a zero-lapped valve: as commanded";
  ValveConfig c = config(ControlMode::kSpoolClosedLoop, 10000);
  c.overlap = 0.1;
  Images im(c);
  Valve v(c);
  ASSERT_TRUE(v.bind(im.valve, nullptr, nullptr));
  im.fb[canopen::slot::kStatusword] = sw::for_state(DeviceState::kActive);
  v.write({ValveRequest::kActive, 0.5, 0}, im.fb, im.out);
  EXPECT_EQ(im.out[im.at(obj::kSpoolSetPoint)], 5500);
  v.write({ValveRequest::kActive, 0.0, 0}, im.fb, im.out);
  EXPECT_EQ(im.out[im.at(obj::kSpoolSetPoint)], 0);
}

TEST(Valve, AxisDemandHoldsTheActualPositionUntilActive) {
  const ValveConfig c = config(ControlMode::kAxisPosition);
  Images im(c);
  Valve v(c);
  ASSERT_TRUE(v.bind(im.valve, nullptr, nullptr));
  im.fb[canopen::slot::kStatusword] = sw::for_state(DeviceState::kHold);
  im.fb[im.at(obj::kAxisPositionActual)] = 4321;
  v.write({ValveRequest::kActive, 0, 0.1}, im.fb, im.out);
  EXPECT_EQ(im.out[im.at(obj::kAxisDemand)], 4321);
  im.fb[canopen::slot::kStatusword] = sw::for_state(DeviceState::kActive);
  v.write({ValveRequest::kActive, 0, 0.1}, im.fb, im.out);
  EXPECT_EQ(im.out[im.at(obj::kAxisDemand)], 10000);
}

TEST(Valve, ReadsASeparateTransducerNode) {
  ValveConfig c = config();
  c.transducer.source = TransducerSource::kNode;
  c.transducer.node = 9;
  c.transducer.entry = kEncoderPositionValue;
  c.scaling.zero_counts = 1'000'000;
  Images im(c);
  Valve v(c);
  std::string error;
  EXPECT_FALSE(v.bind(im.valve, nullptr, &error)) << "no encoder images given";
  EXPECT_EQ(error, "transducer position 0x6004:0 is not mapped in a TPDO of the encoder node");
  ASSERT_TRUE(v.bind(im.valve, &im.encoder, &error)) << error;
  im.enc[static_cast<std::size_t>(im.encoder.find(0x6004, 0))] = 1'020'000;
  EXPECT_DOUBLE_EQ(v.read(im.fb, &im.enc).position, 0.2);
  EXPECT_FALSE(v.read(im.fb, nullptr).has_position);
}

TEST(Valve, BindNamesTheSetPointNotMapped) {
  ValveConfig c = config();
  Images im(c);
  c.set_point = {0x2100, 1, 16, true};  // a vendor object the maps do not carry
  Valve v(c);
  std::string error;
  EXPECT_FALSE(v.bind(im.valve, nullptr, &error));
  EXPECT_EQ(error, "set point 0x2100:1 is not mapped in an RPDO");
  // Unbound, it still runs the state machine (control word) and writes nothing else.
  im.fb[canopen::slot::kStatusword] = sw::for_state(DeviceState::kDisabled);
  v.write({ValveRequest::kHold, 0.3, 0}, im.fb, im.out);
  EXPECT_EQ(im.out[canopen::slot::kControlword], cw::kHold);
}

}  // namespace
}  // namespace jointd::cia408
