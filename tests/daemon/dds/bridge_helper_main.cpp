// A stand-in jointd for the cross-process tests and the latency measurement: a DdsBridge on a
// FakePort whose "loop" writes a snapshot every 2 ms and accepts every command (moves finish at
// once). Prints "ready" when the bridge runs; exits when stdin closes.
//   dds_bridge_helper DOMAIN [--fault-on-move] [--no-rate-cap] [--poll-us N]
//   --fault-on-move  a move is accepted, then faults (following error on joint 2)
#include <time.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "daemon/dds/bridge.hpp"
#include "tests/daemon/dds/fake_port.hpp"

namespace {
std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace jointd;
  if (argc < 2) {
    std::cerr
        << "usage: dds_bridge_helper DOMAIN [--fault-on-move] [--no-rate-cap] [--poll-us N]\n";
    return 2;
  }
  bool fault_on_move = false;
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
    } else {
      std::cerr << "dds_bridge_helper: unknown option " << a << '\n';
      return 2;
    }
  }
  test::FakePort port;
  test::accept_everything(port);
  if (fault_on_move) {
    port.on_submit([&port](const daemon::Command& c) {
      daemon::CommandAck a;
      a.id = c.id;
      port.push_ack(a);
      if (c.kind != daemon::CommandKind::kMoveJoints) return;
      daemon::Event e;
      port.update_current([&](daemon::Status& s) {
        s.state = daemon::ControllerState::kFault;
        s.fault = daemon::FaultKind::kFollowingError;
        s.fault_joint = 1;
        s.fault_value = 0.05;
        s.stamp_ns += 1;
        e.stamp_ns = s.stamp_ns;
      });
      e.kind = daemon::EventKind::kFault;
      e.fault = daemon::FaultKind::kFollowingError;
      e.joint = 1;
      e.value = 0.05;
      port.push_event(e);
    });
  }
  // Snapshots stamped with this host's CLOCK_MONOTONIC, so a reader can measure the latency.
  port.update_current([](daemon::Status& s) { s.stamp_ns = monotonic_ns(); });
  jointd::dds::DdsBridge bridge(port, o);
  bridge.start();
  std::thread loop([&] {
    for (;;) {
      port.update_current([](daemon::Status& s) {
        ++s.sequence;
        s.stamp_ns = monotonic_ns();
      });
      if (!port.publish_current()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  std::cout << "ready" << std::endl;
  for (std::string line; std::getline(std::cin, line);) {
  }
  port.close();
  loop.join();
  bridge.stop();
  return 0;
}
