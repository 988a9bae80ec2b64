// The rig a robot file describes: an incremental encoder in the file's transmission section
// makes that drive count from an unknown value until homed; absolute ones are referenced.
#include "rig/sim/configured_rig.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "drivers/can/loopback_bus.hpp"

namespace jointd::rig {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// arcwelder5 with the waist's encoder made incremental (index at φ = 0.25), and `extra` appended.
std::string arc_welder_with_incremental_waist(const std::string& extra) {
  std::string text = read(std::string(JOINTD_SOURCE_DIR) + "/config/robots/arcwelder5.yaml");
  const std::string absolute = "encoder: {type: absolute, counts_per_rev: 8192}";
  const auto at = text.find(absolute);  // the waist's
  EXPECT_NE(at, std::string::npos);
  text.replace(at, absolute.size(),
               "encoder: {type: incremental, counts_per_rev: 8192, home_position: 0.25}");
  const std::string file = "/tmp/configured_rig_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(file) << text << extra;
  return file;
}

double shaft_counts(const DriveNode& n) {
  return std::floor(n.measured().position * n.scaling().counts_per_rad);
}

TEST(ConfiguredRig, IncrementalEncoderInTheTransmissionStartsUnreferencedWhenAsked) {
  const std::string file =
      arc_welder_with_incremental_waist("\nrig:\n  incremental_encoders: unreferenced\n");
  can::LoopbackBus bus("configured-rig-incremental");
  ConfiguredRig rig(file, {&bus});
  std::remove(file.c_str());
  ASSERT_GE(rig.rig(0).size(), 2u);
  DriveNode& waist = rig.rig(0).node(0);
  EXPECT_FALSE(waist.referenced());
  EXPECT_TRUE(rig.rig(0).node(1).referenced());
  // The waist reads far from its shaft's counts; the absolute lower arm reads them.
  EXPECT_GT(std::abs(static_cast<double>(waist.od().get(0x6064)) - shaft_counts(waist)), 100.0);
  const DriveNode& lower = rig.rig(0).node(1);
  EXPECT_NEAR(static_cast<double>(lower.od().get(0x6064)), shaft_counts(lower), 1.0);
}

// By default every encoder reads referenced (what jointd assumes until it homes the arm).
TEST(ConfiguredRig, EncodersReadReferencedByDefault) {
  const std::string file = arc_welder_with_incremental_waist("");
  can::LoopbackBus bus("configured-rig-default");
  ConfiguredRig rig(file, {&bus});
  std::remove(file.c_str());
  const DriveNode& waist = rig.rig(0).node(0);
  EXPECT_TRUE(waist.referenced());
  EXPECT_NEAR(static_cast<double>(waist.od().get(0x6064)), shaft_counts(waist), 1.0);
}

TEST(ConfiguredRig, IncrementalEncodersKeyIsChecked) {
  const std::string file =
      arc_welder_with_incremental_waist("\nrig:\n  incremental_encoders: sometimes\n");
  can::LoopbackBus bus("configured-rig-bad");
  try {
    ConfiguredRig rig(file, {&bus});
    ADD_FAILURE() << "accepted incremental_encoders: sometimes";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("incremental_encoders"), std::string::npos) << what;
    EXPECT_NE(what.find("sometimes"), std::string::npos) << what;
  }
  std::remove(file.c_str());
}

}  // namespace
}  // namespace jointd::rig
