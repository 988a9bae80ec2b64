// The bridge in another process (dds_bridge_helper: a DdsBridge on a fake controller), reached
// by a client in this one: the way jointd and jointctl meet. One test, a domain of its own.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "protocol/dds/convert.hpp"
#include "tests/daemon/dds/fake_port.hpp"
#include "tests/support/dev_shm.hpp"
#include "tests/support/subprocess.hpp"
#include "tools/dds_client.hpp"

namespace jointd::dds {
namespace {

using tools::Clock;

TEST(DdsBridgeProcess, StatusCommandsAndEventsAcrossProcesses) {
  const std::set<std::string> shm_before = test::fast_dds_shm_entries();
  const int domain = test::unique_domain();
  {
    test::Subprocess helper(DDS_BRIDGE_HELPER_PATH, {std::to_string(domain)});
    ASSERT_EQ(helper.read_line(std::chrono::seconds(10)), std::optional<std::string>("ready"));

    ParticipantOptions o;
    o.domain_id = domain;
    tools::DdsClient client(o);
    const auto deadline = Clock::now() + std::chrono::seconds(5);
    const auto info = client.wait_info(deadline);
    ASSERT_TRUE(info) << "no jointd/info from the helper";
    EXPECT_EQ(info->joint_names, test::three_joint_info().joint_names);

    jointd_msgs::Status a, b;
    ASSERT_TRUE(client.next_status(a, deadline));
    ASSERT_TRUE(client.next_status(b, deadline));
    EXPECT_GT(b.sequence_number(), a.sequence_number());
    ASSERT_EQ(b.joints().size(), 3u);
    EXPECT_DOUBLE_EQ(b.joints()[2].position(), test::numbered_status(0).joints[2].position);

    ASSERT_TRUE(client.wait_ready_for_commands(deadline));
    protocol::Command c;
    c.id = tools::fresh_command_id();
    c.kind = protocol::CommandKind::kMoveJoints;
    c.dofs = 3;
    c.positions = {0.5, 0.25, -0.5};
    client.send(to_msg(c));
    const auto ack = client.wait_ack(c.id, deadline);
    ASSERT_TRUE(ack);
    EXPECT_TRUE(ack->accepted()) << ack->reason();
    // The move "finished": the event names the command, the snapshots show the target.
    jointd_msgs::Event e;
    bool finished = false;
    while (!finished && client.next_event(e, deadline))
      finished = e.kind() == static_cast<std::uint8_t>(protocol::EventKind::kMotionFinished) &&
                 e.command_id() == c.id;
    EXPECT_TRUE(finished);
    EXPECT_EQ(e.text(), "motion finished (command " + std::to_string(c.id) + ")");
    // The first snapshot of the event's loop time or later (an older one may still be queued).
    jointd_msgs::Status s;
    do {
      ASSERT_TRUE(client.next_status(s, deadline));
    } while (s.stamp_ns() < e.stamp_ns());
    EXPECT_EQ(s.last_command_id(), c.id);
    EXPECT_DOUBLE_EQ(s.joints()[1].position(), 0.25);

    // A malformed command across the process boundary: refused, with the reason.
    jointd_msgs::Command bad;
    bad.id(tools::fresh_command_id());
    bad.kind(static_cast<std::uint8_t>(protocol::CommandKind::kJog));
    bad.velocities({0.1, 0.2});
    client.send(bad);
    const auto refused = client.wait_ack(bad.id(), deadline);
    ASSERT_TRUE(refused);
    EXPECT_FALSE(refused->accepted());
    EXPECT_EQ(refused->reason(), "jog velocities: expected 3 values (one per joint), got 2");

    const auto r = helper.finish("", std::chrono::seconds(10));
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  // UDP only: nothing left in /dev/shm by either side (kill -9 would leave SHM files behind).
  const std::set<std::string> added = test::added_since(shm_before);
  EXPECT_TRUE(added.empty()) << *added.begin();
}

}  // namespace
}  // namespace jointd::dds
