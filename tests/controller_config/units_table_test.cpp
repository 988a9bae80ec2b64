// The units-and-signs table (controller_config/units_table.cpp): the numbers a commissioning
// engineer ticks off before power, checked against the files' own figures — the PUMA's signed
// reducers, YG-1's coupled wrist — and printed by --check-config.
#include "controller_config/units_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "daemon/check_config.hpp"

namespace jointd::daemon {
namespace {

TEST(UnitsTable, PumaReducersGiveSignCountsAndTorqueAtTheJoint) {
  const std::vector<JointUnits> u = joint_units(load_controller_config("puma560"));
  ASSERT_EQ(u.size(), 6u);
  // j1: reducer −62.6111, drive 4096 counts per motor revolution, rated torque 1 N·m.
  EXPECT_EQ(u[0].joint, "j1");
  EXPECT_EQ(u[0].unit, "rad");
  EXPECT_NEAR(u[0].per_joint, -62.6111, 1e-9);
  EXPECT_NEAR(u[0].counts_per_unit, -62.6111 * 4096 / (2 * M_PI), 1e-6);
  EXPECT_NEAR(u[0].count_at_joint, 2 * M_PI / (4096 * 62.6111), 1e-12);
  EXPECT_NEAR(u[0].rated_at_joint, -62.6111, 1e-9);
  EXPECT_TRUE(u[0].others.empty());
  EXPECT_EQ(u[0].drive, "j1 (can0, node 1)");
  EXPECT_NEAR(u[1].per_joint, 107.815, 1e-9);  // j2 turns its motor the positive way
}

TEST(UnitsTable, CoupledJointsNameEveryMotorThatTurns) {
  const std::vector<JointUnits> u = joint_units(load_controller_config("yg1"));
  ASSERT_EQ(u.size(), 5u);
  // The wrist bend is driven through the tool-roll motor too (a differential): +bend turns both.
  EXPECT_EQ(u[3].joint, "wrist_bend");
  ASSERT_FALSE(u[3].others.empty());
  EXPECT_EQ(u[3].others[0].motor, 4);
  std::ostringstream out;
  print_units_table(out, u);
  EXPECT_NE(out.str().find("+wrist_bend also turns motor 5"), std::string::npos) << out.str();
}

TEST(UnitsTable, CheckConfigPrintsTheTable) {
  std::ostringstream out, err;
  CheckConfigOptions o;
  o.config_file = "puma560";
  ASSERT_EQ(check_config(o, out, err), 0) << err.str();
  std::ostringstream table;
  print_units_table(table, joint_units(load_controller_config("puma560")));
  EXPECT_NE(out.str().find(table.str()), std::string::npos) << out.str();
}

}  // namespace
}  // namespace jointd::daemon
