// daemon/dds/bridge: a bridge on a fake controller and clients in the same process, over real
// Fast DDS participants (loopback UDP, a domain of its own per test).
#include "daemon/dds/bridge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "drivers/util/clock.hpp"
#include "protocol/dds/convert.hpp"
#include "protocol/dds/topics.hpp"
#include "protocol/idl/ros2_joint_statePubSubTypes.h"
#include "tests/daemon/dds/fake_port.hpp"
#include "tools/dds_client.hpp"

namespace jointd::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using tools::Clock;
using tools::DdsClient;

Clock::time_point in(double s) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

struct DdsBridgeFixture : ::testing::Test {
  test::FakePort port;
  BridgeOptions options;
  std::unique_ptr<DdsBridge> bridge;
  void SetUp() override {
    options.participant.domain_id = test::unique_domain();
    options.participant.participant_id = 0;
    bridge = std::make_unique<DdsBridge>(port, options);
    bridge->start();
  }
  void TearDown() override {
    bridge.reset();
    port.stop_ticking();
  }
  ParticipantOptions client_options(int participant_id = 1) const {
    ParticipantOptions o;
    o.domain_id = options.participant.domain_id;
    o.participant_id = participant_id;
    return o;
  }
  jointd_msgs::CommandAck round_trip(DdsClient& c, const jointd_msgs::Command& m) {
    c.send(m);
    std::optional<jointd_msgs::CommandAck> a = c.wait_ack(m.id(), in(5));
    EXPECT_TRUE(a) << "no ack for command " << m.id();
    return a.value_or(jointd_msgs::CommandAck{});
  }
};

TEST_F(DdsBridgeFixture, StatusAndJointStatesArriveWithNamesAndValues) {
  port.start_ticking(std::chrono::milliseconds(5));
  DdsClient client(client_options());
  const auto info = client.wait_info(in(5));
  ASSERT_TRUE(info);
  EXPECT_EQ(info->joint_names, port.info().joint_names);
  EXPECT_EQ(info->position_max, port.info().position_max);

  jointd_msgs::Status s;
  ASSERT_TRUE(client.next_status(s, in(5)));
  ASSERT_EQ(s.joints().size(), 3u);
  ASSERT_EQ(s.motors().size(), 3u);
  // numbered_status(0) advanced by the ticker: positions unchanged, sequence counting.
  const protocol::Status ref = test::numbered_status(0);
  for (int j = 0; j < 3; ++j) {
    EXPECT_DOUBLE_EQ(s.joints()[j].position(), ref.joints[j].position);
    EXPECT_DOUBLE_EQ(s.joints()[j].velocity(), ref.joints[j].velocity);
    EXPECT_DOUBLE_EQ(s.motors()[j].position(), ref.motors[j].position);
  }
  EXPECT_EQ(s.state(), static_cast<std::uint8_t>(protocol::ControllerState::kActive));
  EXPECT_GT(s.sequence_number(), 0u);
  jointd_msgs::Status later;
  ASSERT_TRUE(client.next_status(later, in(5)));
  EXPECT_GT(later.sequence_number(), s.sequence_number());

  // rt/joint_states, read as a ROS 2 node would: its type name and the joint names.
  fdds::DomainParticipant& p = bridge->participant();
  ParticipantPtr ros = create_participant(client_options(2));
  fdds::TypeSupport type(new sensor_msgs::msg::dds_::JointState_PubSubType());
  EXPECT_EQ(type.get_type_name(), "sensor_msgs::msg::dds_::JointState_");
  type.register_type(ros.get());
  fdds::Topic* topic = ros->create_topic(std::string(kJointStatesTopic), type.get_type_name(),
                                         fdds::TOPIC_QOS_DEFAULT);
  fdds::DataReader* r = ros->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)
                            ->create_datareader(topic, reader_qos(TopicKind::kStreaming));
  ASSERT_NE(r, nullptr);
  sensor_msgs::msg::dds_::JointState_ js;
  fdds::SampleInfo si;
  bool got = false;
  for (const auto deadline = in(5); !got && Clock::now() < deadline;) {
    r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
    got = r->take_next_sample(&js, &si) == ReturnCode_t::RETCODE_OK && si.valid_data;
  }
  ASSERT_TRUE(got) << "no rt/joint_states sample";
  EXPECT_EQ(js.name(), port.info().joint_names);
  ASSERT_EQ(js.position().size(), 3u);
  EXPECT_DOUBLE_EQ(js.position()[1], ref.joints[1].position);
  EXPECT_DOUBLE_EQ(js.effort()[2], ref.joints[2].effort);
  // Wall-clock stamp (ROS 2 tools expect it): the snapshot's CLOCK_MONOTONIC stamp moved to
  // CLOCK_REALTIME (the fake loop's stamps are not of now, so not "within a second of now").
  const double offset_s = 1e-9 * static_cast<double>(util::realtime_minus_monotonic_ns());
  const double stamp_s = js.header().stamp().sec() + 1e-9 * js.header().stamp().nanosec();
  EXPECT_NEAR(stamp_s - offset_s, 1e-9 * static_cast<double>(later.stamp_ns()), 5.0);
  (void)p;
}

TEST_F(DdsBridgeFixture, CommandsReachSubmitIntactAndLoopAcksComeBack) {
  test::accept_everything(port);
  DdsClient client(client_options());
  ASSERT_TRUE(client.wait_ready_for_commands(in(5)));
  protocol::Command c;
  c.id = tools::fresh_command_id();
  c.kind = protocol::CommandKind::kMoveJoints;
  c.dofs = 3;
  c.positions = {0.5, -0.25, 1.0};
  c.speed_scale = 0.75;
  c.synchronization = protocol::SyncMode::kNone;
  c.waypoint_count = 1;
  c.waypoints[0] = {0.1, 0.2, 0.3};
  const jointd_msgs::CommandAck a = round_trip(client, to_msg(c));
  EXPECT_TRUE(a.accepted()) << a.reason();
  EXPECT_EQ(a.reason(), "accepted");
  const std::vector<protocol::Command> got = port.submitted();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, c.id);
  EXPECT_EQ(got[0].kind, c.kind);
  EXPECT_EQ(got[0].dofs, 3);
  EXPECT_EQ(got[0].positions, c.positions);
  EXPECT_EQ(got[0].speed_scale, 0.75);
  EXPECT_EQ(got[0].synchronization, protocol::SyncMode::kNone);
  ASSERT_EQ(got[0].waypoint_count, 1);
  EXPECT_EQ(got[0].waypoints[0], c.waypoints[0]);
}

TEST_F(DdsBridgeFixture, LoopRefusalsComeBackWithTheirSentence) {
  port.on_submit([this](const protocol::Command& c) {
    protocol::CommandAck a;
    a.id = c.id;
    a.code = protocol::AckCode::kWrongState;
    a.state = static_cast<std::uint8_t>(protocol::ControllerState::kInactive);
    a.detail = static_cast<std::uint8_t>(c.kind);
    port.push_ack(a);
  });
  DdsClient client(client_options());
  ASSERT_TRUE(client.wait_ready_for_commands(in(5)));
  protocol::Command c;
  c.id = 77;
  c.kind = protocol::CommandKind::kJog;
  c.dofs = 3;
  c.velocities = {0.1, 0, -0.1};
  c.has_velocities = true;
  const jointd_msgs::CommandAck a = round_trip(client, to_msg(c));
  EXPECT_FALSE(a.accepted());
  EXPECT_EQ(a.code(), static_cast<std::uint8_t>(protocol::AckCode::kWrongState));
  EXPECT_EQ(a.reason(), "jog is not possible in state inactive (enable it first: jointctl enable)");
}

TEST_F(DdsBridgeFixture, MalformedCommandsAreRefusedWithAReasonAndNeverSubmitted) {
  test::accept_everything(port);
  DdsClient client(client_options());
  ASSERT_TRUE(client.wait_ready_for_commands(in(5)));
  jointd_msgs::Command bad_kind;
  bad_kind.id(1001);
  bad_kind.kind(200);
  jointd_msgs::Command short_move;
  short_move.id(1002);
  short_move.kind(static_cast<std::uint8_t>(protocol::CommandKind::kMoveJoints));
  short_move.positions({0.1});
  short_move.speed_scale(1);
  jointd_msgs::Command nan_move = short_move;
  nan_move.id(1003);
  nan_move.positions({0, std::numeric_limits<double>::quiet_NaN(), 0});
  jointd_msgs::Command huge = short_move;
  huge.id(1004);
  huge.positions(std::vector<double>(1000, 0.0));
  const std::pair<jointd_msgs::Command, std::string> cases[] = {
      {bad_kind, "unknown command kind 200"},
      {short_move, "expected 3 values (one per joint), got 1"},
      {nan_move, "joint 2 (shoulder): target position nan is not a finite number"},
      {huge, "got 1000"},
  };
  for (const auto& [m, reason] : cases) {
    const jointd_msgs::CommandAck a = round_trip(client, m);
    EXPECT_FALSE(a.accepted()) << reason;
    EXPECT_EQ(a.code(), static_cast<std::uint8_t>(protocol::AckCode::kBadShape));
    EXPECT_NE(a.reason().find(reason), std::string::npos) << a.reason();
  }
  EXPECT_TRUE(port.submitted().empty());
  // And the bridge still works.
  jointd_msgs::Command ok;
  ok.id(1005);
  ok.kind(static_cast<std::uint8_t>(protocol::CommandKind::kEnable));
  EXPECT_TRUE(round_trip(client, ok).accepted());
  EXPECT_EQ(bridge->counters().commands_refused, 4u);
}

// A peer that writes arbitrary bytes as "jointd_msgs::Command" (what a broken or hostile client
// could put on the wire).
class RawBytesType : public fdds::TopicDataType {
 public:
  RawBytesType() {
    setName("jointd_msgs::Command");
    m_typeSize = 64;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<const std::vector<std::uint8_t>*>(data);
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] {
      return static_cast<std::uint32_t>(static_cast<std::vector<std::uint8_t>*>(data)->size());
    };
  }
  void* createData() override { return new std::vector<std::uint8_t>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<std::uint8_t>*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

TEST_F(DdsBridgeFixture, UndecodableSamplesAreDroppedAndTheBridgeGoesOn) {
  test::accept_everything(port);
  ParticipantPtr rogue = create_participant(client_options(2));
  fdds::TypeSupport type(new RawBytesType());
  ASSERT_EQ(type.register_type(rogue.get()), ReturnCode_t::RETCODE_OK);
  fdds::Topic* topic = rogue->create_topic(std::string(kCommandTopic), type.get_type_name(),
                                           fdds::TOPIC_QOS_DEFAULT);
  fdds::DataWriter* w = rogue->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)
                            ->create_datawriter(topic, writer_qos(TopicKind::kCommands));
  ASSERT_NE(w, nullptr);
  for (const auto deadline = in(5); Clock::now() < deadline;) {
    fdds::PublicationMatchedStatus st;
    w->get_publication_matched_status(st);
    if (st.current_count > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  // An unknown encapsulation kind (fastcdr throws BadParamException), a truncated sample
  // (NotEnoughMemoryException), a sequence length far beyond the payload.
  std::vector<std::vector<std::uint8_t>> samples = {
      {0x3c, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8},
      {0x00, 0x01, 0, 0, 7, 0, 0, 0},
      {0x00, 0x01, 0, 0, 7, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0xff, 0xff, 0xff, 0x7f},
  };
  for (auto& bytes : samples) ASSERT_TRUE(w->write(&bytes));
  ASSERT_EQ(w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0)),
            ReturnCode_t::RETCODE_OK);
  // The bridge thread survived them, and serves the next command.
  DdsClient client(client_options(1));
  ASSERT_TRUE(client.wait_ready_for_commands(in(5)));
  jointd_msgs::Command ok;
  ok.id(4242);
  ok.kind(static_cast<std::uint8_t>(protocol::CommandKind::kStop));
  const jointd_msgs::CommandAck a = round_trip(client, ok);
  EXPECT_TRUE(a.accepted()) << a.reason();
  EXPECT_EQ(bridge->counters().commands_received, 1u);
  ASSERT_EQ(port.submitted().size(), 1u);
  EXPECT_EQ(port.submitted()[0].id, 4242u);
}

TEST_F(DdsBridgeFixture, EventsAreTransientLocalForALateJoiner) {
  for (int i = 0; i < 3; ++i) {
    protocol::Event e;
    e.stamp_ns = 100 + i;
    e.kind = protocol::EventKind::kFault;
    e.fault = protocol::FaultKind::kFollowingError;
    e.joint = i;
    e.value = 0.01 * (i + 1);
    port.push_event(e);
  }
  for (const auto deadline = in(5);
       bridge->counters().events_published < 3 && Clock::now() < deadline;)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(bridge->counters().events_published, 3u);
  // Only now does the client exist.
  DdsClient late(client_options());
  std::vector<jointd_msgs::Event> got;
  jointd_msgs::Event e;
  while (got.size() < 3 && late.next_event(e, in(5))) got.push_back(e);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].stamp_ns(), 100);
  EXPECT_EQ(got[2].text(), "fault following_error on joint 3 (elbow): 0.03");
}

// For tests that make a bridge with options of their own: a domain of its own, participant 0.
BridgeOptions own_bridge_options() {
  BridgeOptions o;
  o.participant.domain_id = test::unique_domain();
  o.participant.participant_id = 0;
  return o;
}

// A client of that bridge (participant 1).
ParticipantOptions client_of(const BridgeOptions& bridge) {
  ParticipantOptions p;
  p.domain_id = bridge.participant.domain_id;
  p.participant_id = 1;
  return p;
}

TEST(DdsBridge, CapsTheStatusRateButPublishesTheNewest) {
  test::FakePort port;
  BridgeOptions o = own_bridge_options();
  o.max_status_rate_hz = 1;  // at most one a second
  DdsBridge bridge(port, o);
  bridge.start();
  DdsClient client(client_of(o));
  ASSERT_TRUE(client.wait_info(in(5)));
  const auto deadline = in(5);  // the status writer matched the client's reader too
  while (bridge.status_readers() == 0 && Clock::now() < deadline) std::this_thread::yield();
  ASSERT_GT(bridge.status_readers(), 0);
  // 5 snapshots in 0.1 s: the first goes out at once, the newest (5) when due, none between.
  for (std::uint64_t k = 1; k <= 5; ++k) {
    port.push_status(test::numbered_status(k));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  jointd_msgs::Status s;
  ASSERT_TRUE(client.next_status(s, in(3)));
  EXPECT_EQ(s.sequence_number(), 1u);
  ASSERT_TRUE(client.next_status(s, in(3)));
  EXPECT_EQ(s.sequence_number(), 5u);
  bridge.stop();
  EXPECT_EQ(bridge.counters().status_published, 2u);
}

// Records every outcome the bridge reports (bridge thread) for the test thread to look at.
struct RecordingObserver : AckObserver {
  std::mutex m;
  std::vector<std::pair<protocol::CommandAck, std::string>> acks;
  void on_ack(const protocol::CommandAck& a, const std::string& reason) override {
    std::lock_guard<std::mutex> l(m);
    acks.emplace_back(a, reason);
  }
  std::size_t count() {
    std::lock_guard<std::mutex> l(m);
    return acks.size();
  }
};

// Every command the bridge takes has its outcome reported, whoever refused it: the bridge's
// shape check, the in-flight limit (busy, so the loop's rings never overflow), the loop.
TEST(DdsBridgeOutcomes, EveryCommandsOutcomeReachesTheObserverAndInFlightIsBounded) {
  test::FakePort port;  // no loop yet: submitted commands wait for their ack
  RecordingObserver observer;
  BridgeOptions o = own_bridge_options();
  o.max_commands_in_flight = 2;
  o.ack_observer = &observer;
  DdsBridge bridge(port, o);
  bridge.start();
  DdsClient client(client_of(o));
  ASSERT_TRUE(client.wait_ready_for_commands(in(5)));

  protocol::Command c;
  c.kind = protocol::CommandKind::kStop;
  for (std::uint64_t id = 1; id <= 5; ++id) {
    c.id = id;
    client.send(to_msg(c));
  }
  protocol::Command bad;
  bad.id = 6;
  bad.kind = protocol::CommandKind::kJog;
  bad.dofs = 1;  // three joints
  bad.has_velocities = true;
  client.send(to_msg(bad));
  // Ids 3, 4, 5 refused busy by the bridge, 6 by its shape check; 1 and 2 wait for the loop.
  std::set<std::uint64_t> refused;
  while (refused.size() < 4) {
    const std::optional<jointd_msgs::CommandAck> a =
        client.wait_ack(refused.empty() ? 3 : *refused.rbegin() + 1, in(5));
    ASSERT_TRUE(a) << "after " << refused.size() << " refusals";
    EXPECT_FALSE(a->accepted());
    refused.insert(a->id());
  }
  EXPECT_EQ(port.submitted().size(), 2u);
  EXPECT_EQ(observer.count(), 4u);
  EXPECT_EQ(bridge.counters().in_flight, 2u);
  for (std::uint64_t id = 1; id <= 2; ++id) {
    protocol::CommandAck a;
    a.id = id;
    port.push_ack(a);
  }
  ASSERT_TRUE(client.wait_ack(2, in(5)));
  bridge.stop();
  ASSERT_EQ(observer.count(), 6u);
  std::set<std::uint64_t> ids;
  for (const auto& [a, reason] : observer.acks) {
    ids.insert(a.id);
    if (a.id >= 3 && a.id <= 5) {
      EXPECT_EQ(a.code, protocol::AckCode::kBusy);
      EXPECT_EQ(reason, "command queue full: try again");
    }
    if (a.id == 6) {
      EXPECT_EQ(reason, "jog velocities: expected 3 values (one per joint), got 1");
    }
    if (a.id <= 2) {
      EXPECT_TRUE(a.accepted());
    }
  }
  EXPECT_EQ(ids, (std::set<std::uint64_t>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(bridge.counters().in_flight, 0u);
  EXPECT_EQ(bridge.counters().acks_published, 6u);
}

}  // namespace
}  // namespace jointd::dds
