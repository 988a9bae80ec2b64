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
  protocol::ControllerInfo info;
  info.motor_names = {"m1", "m2"};
  const json::Value v = status_json(s, info);
  const json::Value& motors = v.at("motors");
  EXPECT_EQ(motors[0].at("drive_state").get<std::string>(), "operation enabled");
  EXPECT_EQ(motors[1].at("drive_state").get<std::string>(),
            "no contact (last heard: operation enabled)");
  EXPECT_TRUE(motors[1].at("comm_fault").get<bool>());
}

// Counters and stamps are integers and print every digit (a double would print 3.664e+09).
TEST(DdsJson, StampsAndCountersPrintAsIntegers) {
  jointd_msgs::Status s;
  s.stamp_ns(3'664'000'000);
  s.sequence_number(4'000'000'123ull);
  s.last_command_id(12);
  const std::string text = json::dump(status_json(s, protocol::ControllerInfo{}));
  EXPECT_NE(text.find(R"("stamp_ns":3664000000,)"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("sequence":4000000123,)"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("last_command_id":12,)"), std::string::npos) << text;
  jointd_msgs::Event e;
  e.stamp_ns(1'765'432'109'876'543'210);
  const std::string event = json::dump(event_json(e));
  EXPECT_NE(event.find(R"("stamp_ns":1765432109876543210)"), std::string::npos) << event;
}

}  // namespace
}  // namespace jointd::tools
