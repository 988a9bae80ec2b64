// jointctl's JSON of a status sample: what an operator reads about each drive.
#include "tools/dds_json.hpp"

#include <gtest/gtest.h>

#include "drivers/cia402/power_state.hpp"

namespace jointd::tools {
namespace {

TEST(DdsJson, ADriveThatStoppedTalkingIsNotShownAsEnabled) {
  jointd_msgs::Status s;
  s.motors().resize(2);
  for (auto& m : s.motors())
    m.drive_state(static_cast<std::uint8_t>(cia402::PowerState::kOperationEnabled));
  s.motors()[1].comm_fault(true);
  daemon::ControllerInfo info;
  info.motor_names = {"m1", "m2"};
  const json::Value v = status_json(s, info);
  const json::Value& motors = *v.find("motors");
  EXPECT_EQ(motors[0].find("drive_state")->as_string(), "operation enabled");
  EXPECT_EQ(motors[1].find("drive_state")->as_string(),
            "no contact (last heard: operation enabled)");
  EXPECT_TRUE(motors[1].find("comm_fault")->as_bool());
}

}  // namespace
}  // namespace jointd::tools
