// A stand-in jointd for the cross-process tests and the latency measurement: a DdsBridge on a
// FakePort whose "loop" writes a snapshot every 2 ms and rings the bridge's doorbell as jointd's
// loop does (paced the same way: absolute CLOCK_MONOTONIC deadlines, the bridge told the
// period), and accepts every command (moves finish at once). Half a period after each snapshot
// it writes the same snapshot on a bare Fast DDS writer (topic bench/bare_status, same type and
// QoS as jointd/status): bench_dds's reference pair. Prints "ready" when the bridge runs; a line
// "counters" on stdin prints "counters K=V ..." (the bridge's watch counters and this process's
// CPU time); exits when stdin closes.
//   dds_bridge_helper DOMAIN [--fault-on-move] [--no-rate-cap] [--poll-us N] [--no-watch]
//                     [--security DIR] [--dds-profile FILE]
//   --fault-on-move  a move is accepted, then faults (following error on joint 2)
//   --poll-us N      no doorbell: the bridge polls every N µs (the old way, for comparison)
//   --no-watch       the bridge is not told the loop's period: it sleeps until rung
#include <sys/prctl.h>
#include <time.h>

#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "daemon/dds/bridge.hpp"
#include "drivers/util/clock.hpp"
#include "drivers/util/pacer.hpp"
#include "protocol/dds/convert.hpp"
#include "protocol/dds/topics.hpp"
#include "protocol/idl/jointd_msgsPubSubTypes.h"
#include "tests/daemon/dds/fake_port.hpp"

namespace {
using jointd::util::clock_ns;
std::int64_t monotonic_ns() { return jointd::util::monotonic_now_ns(); }

constexpr std::int64_t kPeriodNs = 2'000'000;  // the fake loop's cycle
}  // namespace

int main(int argc, char** argv) {
  using namespace jointd;
  if (argc < 2) {
    std::cerr
        << "usage: dds_bridge_helper DOMAIN [--fault-on-move] [--no-rate-cap] [--poll-us N] "
           "[--no-watch] [--security DIR] [--dds-profile FILE]\n";
    return 2;
  }
  bool fault_on_move = false;
  bool poll = false;
  bool watch = true;
  util::Doorbell bell;
  jointd::dds::BridgeOptions o;
  o.participant.domain_id = std::atoi(argv[1]);
  o.participant.name = "jointd_test_helper";
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--fault-on-move") {
      fault_on_move = true;
    } else if (a == "--no-rate-cap") {
      o.max_status_rate_hz = 0;
    } else if (a == "--poll-us" && i + 1 < argc) {
      o.poll_period = std::chrono::microseconds(std::atoi(argv[++i]));
      poll = true;
    } else if (a == "--no-watch") {
      watch = false;
    } else if (a == "--security" && i + 1 < argc) {
      o.participant.security_dir = argv[++i];
    } else if (a == "--dds-profile" && i + 1 < argc) {
      o.participant.profile_file = argv[++i];
    } else {
      std::cerr << "dds_bridge_helper: unknown option " << a << '\n';
      return 2;
    }
  }
  test::FakePort port;
  test::accept_everything(port);
  if (fault_on_move) {
    port.on_submit([&port](const protocol::Command& c) {
      protocol::CommandAck a;
      a.id = c.id;
      port.push_ack(a);
      if (c.kind != protocol::CommandKind::kMoveJoints) return;
      protocol::Event e;
      port.update_current([&](protocol::Status& s) {
        s.state = protocol::ControllerState::kFault;
        s.fault = protocol::FaultKind::kFollowingError;
        s.fault_joint = 1;
        s.fault_value = 0.05;
        s.stamp_ns += 1;
        e.stamp_ns = s.stamp_ns;
      });
      e.kind = protocol::EventKind::kFault;
      e.fault = protocol::FaultKind::kFollowingError;
      e.joint = 1;
      e.value = 0.05;
      port.push_event(e);
    });
  }
  // Snapshots stamped with this host's CLOCK_MONOTONIC, so a reader can measure the latency.
  port.update_current([](protocol::Status& s) { s.stamp_ns = monotonic_ns(); });
  if (!poll) o.wake = &bell;
  o.watch_loop = !poll && watch;
  jointd::dds::DdsBridge bridge(port, o);
  // The reference pair's writer, on the bridge's own participant.
  namespace fdds = eprosima::fastdds::dds;
  fdds::DomainParticipant& dp = bridge.participant();
  fdds::TypeSupport bare_type(new jointd_msgs::StatusPubSubType());
  bare_type.register_type(&dp);
  fdds::Topic* bare_topic =
      dp.create_topic("bench/bare_status", bare_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* bare_pub = dp.create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataWriter* bare = bare_pub->create_datawriter(
      bare_topic, jointd::dds::writer_qos(jointd::dds::TopicKind::kStreaming));
  // Secured, the jointd identity may not write bench/*: no reference pair then.
  if (bare == nullptr && o.participant.security_dir.empty()) {
    std::cerr << "dds_bridge_helper: cannot create the bare writer\n";
    return 1;
  }
  // The reference round trip: a bare command reader whose listener answers each command with a
  // bare ack of its id in Fast DDS's receive thread (bench/bare_command -> bench/bare_ack, the
  // QoS of jointd/command and jointd/command_ack): what DDS alone costs a command's round trip.
  // The same once more best effort (bench/bare_command_be -> bench/bare_ack_be): what Fast DDS's
  // reliability costs it (docs/dds.md).
  struct Echo : fdds::DataReaderListener {
    fdds::DataWriter* acks = nullptr;
    fdds::DataReader* commands = nullptr;
    jointd_msgs::Command command;
    jointd_msgs::CommandAck ack;
    void on_data_available(fdds::DataReader* r) override {
      fdds::SampleInfo si;
      while (r->take_next_sample(&command, &si) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
        if (si.valid_data) {
          ack.id(command.id());
          ack.accepted(true);
          acks->write(&ack);
        }
    }
  };
  Echo echoes[2];
  if (bare != nullptr) {
    fdds::TypeSupport command_type(new jointd_msgs::CommandPubSubType());
    command_type.register_type(&dp);
    fdds::TypeSupport ack_type(new jointd_msgs::CommandAckPubSubType());
    ack_type.register_type(&dp);
    fdds::Subscriber* bare_sub = dp.create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    for (int i = 0; i < 2; ++i) {
      const bool best_effort = i == 1;
      const std::string suffix = best_effort ? "_be" : "";
      fdds::Topic* command_topic = dp.create_topic(
          "bench/bare_command" + suffix, command_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
      fdds::Topic* ack_topic = dp.create_topic("bench/bare_ack" + suffix, ack_type.get_type_name(),
                                               fdds::TOPIC_QOS_DEFAULT);
      fdds::DataWriterQos wq = jointd::dds::writer_qos(jointd::dds::TopicKind::kAcks);
      fdds::DataReaderQos rq = jointd::dds::reader_qos(jointd::dds::TopicKind::kCommands);
      if (best_effort) {
        wq.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
        wq.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
        rq.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
      }
      echoes[i].acks = bare_pub->create_datawriter(ack_topic, wq);
      echoes[i].commands = bare_sub->create_datareader(command_topic, rq, &echoes[i],
                                                       fdds::StatusMask::data_available());
      if (echoes[i].acks == nullptr || echoes[i].commands == nullptr) {
        std::cerr << "dds_bridge_helper: cannot create the bare echo\n";
        return 1;
      }
    }
  }
  bridge.start();
  std::thread loop([&] {
    // jointd's loop runs SCHED_FIFO where it may, which has no timer slack; this one need not be
    // real-time, only as punctual.
    (void)prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
    jointd_msgs::Status bare_msg;
    util::Pacer pacer(kPeriodNs);  // as jointd's loop
    for (;;) {
      (void)pacer.wait();
      const std::int64_t next = pacer.next_deadline_ns();
      port.update_current([](protocol::Status& s) {
        ++s.sequence;
        s.stamp_ns = monotonic_ns();
      });
      if (!port.publish_current()) break;
      bell.ring(next);  // as jointd: its next deadline
      util::sleep_until_ns(next - kPeriodNs / 2);
      protocol::Status s;
      port.update_current([&](protocol::Status& c) {
        s = c;
        s.stamp_ns = monotonic_ns();
      });
      jointd::dds::to_msg(s, port.info(), bare_msg);
      if (bare != nullptr) bare->write(&bare_msg);
    }
  });
  std::cout << "ready" << std::endl;
  for (std::string line; std::getline(std::cin, line);) {
    if (line != "counters") continue;
    const jointd::dds::BridgeCounters c = bridge.counters();
    std::cout << "counters watch_ns=" << c.watch_ns << " rings_watched=" << c.rings_watched
              << " watches_missed=" << c.watches_missed
              << " commands_in_listener=" << c.commands_in_listener
              << " cpu_ns=" << clock_ns(CLOCK_PROCESS_CPUTIME_ID)
              << " wall_ns=" << monotonic_ns() << std::endl;
  }
  port.close();
  loop.join();
  for (Echo& e : echoes)
    if (e.commands != nullptr) e.commands->set_listener(nullptr);
  bridge.stop();
  return 0;
}
