// jointsim as a separate process on udp://127.0.0.1, met by the drivers library in this process:
// the scanner finds its drives (0x1000 low word 0x0192), the boot sequence and the master run
// them in CSP, an injected fault shows up as EMCY, SIGTERM stops it cleanly; bad arguments exit 2.
// The hydraulic arm's CiA 408 valves: scanned by profile and device state, booted from the robot
// file, driven through the device state machine by cia408::Valve, a supply loss seen as EMCY, the
// fail-safe spool once the master falls silent, and the trace decoded by tshark.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "config/canopen_loader.hpp"
#include "config/robot_loader.hpp"
#include "drivers/can/udp_bus.hpp"
#include "drivers/canopen/boot_sequence.hpp"
#include "drivers/canopen/master.hpp"
#include "drivers/canopen/scanner.hpp"
#include "drivers/cia402/drive.hpp"
#include "drivers/cia408/valve.hpp"
#include "drivers/trace/trace_recorder.hpp"
#include "tests/rig/support/rig_harness.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/cycle_clock.hpp"
#include "tests/support/run_command.hpp"

namespace jointd::rig {
namespace {

using test::Subprocess;
using test::mono_ns;

const std::string kJointsim = std::string(JOINTD_BINARY_DIR) + "/bin/jointsim";
const std::string kConfig =
    std::string(JOINTD_SOURCE_DIR) + "/tests/rig/sim/data/rig_two_drives.yaml";

std::string uri(int remote, int local) {
  return "udp://127.0.0.1:" + std::to_string(remote) + "?local=" + std::to_string(local);
}

std::unique_ptr<can::UdpBus> client_bus(int remote, int local) {
  can::UdpBusOptions o;
  o.remote_port = static_cast<std::uint16_t>(remote);
  o.local_port = static_cast<std::uint16_t>(local);
  std::string e;
  auto b = can::UdpBus::open(o, &e);
  EXPECT_TRUE(b) << e;
  return b;
}

// Boot timeouts for a master talking to jointsim in another process over loopback UDP.
void boot_timeouts(canopen::BusConfig& cfg) {
  for (auto& n : cfg.nodes) {
    n.timeouts.sdo_s = 0.2;
    n.timeouts.boot_up_s = 2.0;
    n.timeouts.operational_s = 1.0;
    n.master_timeout_s = 0.2;
    n.heartbeat_timeout_s = 0.2;
  }
}

// Runs the master's boot sequence against the bus for up to 10 s of wall time; empty when every
// node booted, else the sequence's report.
std::string boot_all(const canopen::BusConfig& cfg, can::Bus& bus) {
  canopen::BootSequence seq(cfg);
  seq.start(mono_ns());
  const std::int64_t end = mono_ns() + 10'000'000'000;
  while (!seq.finished() && mono_ns() < end) {
    can::CanFrame f;
    while (bus.receive(f, mono_ns()) == can::BusResult::kOk) seq.on_frame(f, mono_ns());
    seq.step(mono_ns(), bus);
    bus.flush();
    usleep(1000);
  }
  return seq.all_ok() ? std::string() : seq.report_text();
}

// Scans the nodes for up to 5 s of wall time; what answered.
std::vector<canopen::ScanEntry> scan(can::Bus& bus, std::vector<std::uint8_t> nodes) {
  canopen::ScanOptions so;
  so.nodes = std::move(nodes);
  so.timing = {200'000'000, 0};
  canopen::Scanner scanner(so);
  const std::int64_t end = mono_ns() + 5'000'000'000;
  while (!scanner.finished() && mono_ns() < end) {
    can::CanFrame f;
    while (bus.receive(f, mono_ns()) == can::BusResult::kOk) scanner.on_frame(f, mono_ns());
    scanner.step(mono_ns(), bus);
    bus.flush();
    usleep(1000);
  }
  EXPECT_TRUE(scanner.finished());
  return scanner.results();
}

TEST(JointsimProcess, ScannerFindsTheCia402Drives) {
  const int sim_port = 26101, client_port = 26102;
  Subprocess sim;
  ASSERT_TRUE(sim.start({kJointsim, "--config", kConfig, "--bus", uri(client_port, sim_port)}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim.wait_for_stderr("jointsim: ready", 10)) << sim.err();
  auto bus = client_bus(sim_port, client_port);
  ASSERT_TRUE(bus);
  const auto found = scan(*bus, {1, 2, 3});
  ASSERT_EQ(found.size(), 2u) << sim.err();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(found[i].node, i + 1);
    EXPECT_EQ(found[i].device_type & 0xFFFF, 0x0192u);
    EXPECT_EQ(found[i].device_name, "jointsim joint" + std::to_string(i + 1));
    EXPECT_TRUE(found[i].has_identity);
    EXPECT_EQ(found[i].serial, i + 1);
  }
  kill(sim.pid(), SIGTERM);
  EXPECT_EQ(sim.wait_exit(5), 0);
  EXPECT_NE(sim.err().find("jointsim: stopped"), std::string::npos) << sim.err();
}

TEST(JointsimProcess, MasterBootsAndRunsTheDrivesInCspAndSeesAnInjectedFault) {
  const int sim_port = 26111, client_port = 26112;
  Subprocess sim;
  ASSERT_TRUE(sim.start({kJointsim, "--config", kConfig, "--bus", uri(client_port, sim_port),
                         "--fault", "drive_fault:node=2:t=1.5:code=0x4310"}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim.wait_for_stderr("jointsim: ready", 10)) << sim.err();
  auto bus = client_bus(sim_port, client_port);
  ASSERT_TRUE(bus);
  cia402::DriveConfig dc;
  dc.mode = cia402::Mode::kCyclicPosition;
  dc.quick_stop_option = 2;
  dc.fault_reaction_option = 2;
  canopen::BusConfig cfg = test::rig_bus_config(2, cia402::Mode::kCyclicPosition, dc);
  boot_timeouts(cfg);
  {
    const std::string report = boot_all(cfg, *bus);
    ASSERT_TRUE(report.empty()) << report << sim.err();
  }
  canopen::Master master(cfg, *bus, 0.002);
  std::vector<cia402::Drive> drives(2, cia402::Drive(dc));
  bool enabled = false, emcy_seen = false;
  double worst = 0;
  const std::int64_t t_start = mono_ns();
  int cycles = 0;
  test::CycleClock clock(2'000'000);
  for (; cycles < 1500 && !(emcy_seen && cycles > 900); ++cycles) {
    const std::int64_t now = clock.wait();
    master.process_rx(now);
    const double t = cycles * 0.002;
    for (std::size_t i = 0; i < 2; ++i) {
      cia402::DriveCommand c;
      c.request = cia402::DriveRequest::kOperationEnabled;
      c.position = 0.5 * std::sin(2 * M_PI * 0.5 * t);
      drives[i].write(c, master.feedback(i), master.command(i));
    }
    master.send_cycle(now);
    const auto fb = drives[0].read(master.feedback(0));
    if (fb.state == cia402::PowerState::kOperationEnabled) {
      if (!enabled)
        enabled = true;
      else if (cycles > 300) {
        const double e = std::abs(fb.position - 0.5 * std::sin(2 * M_PI * 0.5 * t));
        worst = std::max(worst, e);
      }
    }
    if (master.status(1).emcy_count > 0 && master.status(1).last_emcy.error_code == 0x4310)
      emcy_seen = true;
  }
  (void)t_start;
  EXPECT_TRUE(enabled) << sim.err();
  // The feedback lags the setpoint by the SYNC round trip (a few cycles of ≤ 1.6 rad/s).
  EXPECT_LT(worst, 0.05);
  EXPECT_TRUE(emcy_seen) << sim.err();
  EXPECT_TRUE(drives[1].read(master.feedback(1)).state == cia402::PowerState::kFault ||
              drives[1].read(master.feedback(1)).state == cia402::PowerState::kFaultReactionActive);
  kill(sim.pid(), SIGINT);
  EXPECT_EQ(sim.wait_exit(5), 0);
  EXPECT_NE(sim.err().find("start drive_fault:node=2:t=1.5:code=0x4310"), std::string::npos)
      << sim.err();
}

// A shipped robot file as it is (robot, transmission, drives: plants:, canopen:):
// jointsim serves the coupled arm plant; the master holds it in CSP against gravity.
struct ShippedArm {
  const char* robot;
  int sim_port;
};

class JointsimServesShippedArm : public ::testing::TestWithParam<ShippedArm> {};

TEST_P(JointsimServesShippedArm, MasterBootsAndHoldsItInCsp) {
  const ShippedArm arm = GetParam();
  const std::string robot_file =
      std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + arm.robot + ".yaml";
  const kin::Model model = config::load_robot_model(robot_file);
  const int axes = model.nq;
  const auto un = static_cast<std::size_t>(axes);
  std::string text;
  {
    FILE* f = std::fopen(robot_file.c_str(), "r");
    ASSERT_TRUE(f);
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    std::fclose(f);
  }
  // The shipped files carry their canopen: section; a file without one gets it here.
  if (text.find("\ncanopen:") == std::string::npos) {
    text +=
        "\ncanopen:\n  cycle_rate: 500\n  buses:\n    - name: can0\n      uri: loopback://x\n"
        "      master_heartbeat: 0.01\n      drives:\n";
    for (int i = 0; i < axes; ++i)
      text += std::string("        - name: ") + model.joints[static_cast<std::size_t>(i)].name +
              "\n          node: " + std::to_string(i + 1) +
              "\n          mode: csp\n"
              "          heartbeat: {producer: 0.01, timeout: 0.2, master_timeout: 0.2}\n"
              "          scaling: {counts_per_rev: 4096, velocity_units_per_rev_s: 4096, "
              "rated_torque: 1.0}\n"
              "          rpdo:\n            - {number: 1, transmission_type: 1, map: [controlword, "
              "target_position]}\n"
              "          tpdo:\n            - {number: 1, transmission_type: 1, map: [statusword, "
              "position_actual, torque_actual]}\n";
  }
  const std::string file =
      "/tmp/jointsim_" + std::string(arm.robot) + "_" + std::to_string(getpid()) + ".yaml";
  {
    FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_TRUE(f);
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  const int sim_port = arm.sim_port, client_port = arm.sim_port + 1;
  Subprocess sim;
  ASSERT_TRUE(sim.start({kJointsim, "--config", file, "--bus", uri(client_port, sim_port)}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim.wait_for_stderr("jointsim: ready", 10)) << sim.err();
  std::string nodes = "serving nodes 1";
  for (int i = 2; i <= axes; ++i) nodes += "," + std::to_string(i);
  EXPECT_NE(sim.err().find(nodes), std::string::npos) << sim.err();
  auto bus = client_bus(sim_port, client_port);
  ASSERT_TRUE(bus);
  cia402::DriveConfig dc;
  dc.mode = cia402::Mode::kCyclicPosition;
  canopen::BusConfig cfg = test::rig_bus_config(axes, cia402::Mode::kCyclicPosition, dc);
  boot_timeouts(cfg);
  {
    const std::string report = boot_all(cfg, *bus);
    ASSERT_TRUE(report.empty()) << report << sim.err();
  }
  canopen::Master master(cfg, *bus, 0.002);
  std::vector<cia402::Drive> drives(un, cia402::Drive(dc));
  std::vector<double> hold(un, 0.0), last(un, 0.0);
  bool have_hold = false;
  int enabled_cycles = 0;
  test::CycleClock clock(2'000'000);
  for (int cycle = 0; cycle < 600; ++cycle) {
    const std::int64_t now = clock.wait();
    master.process_rx(now);
    if (!have_hold && cycle == 20)
      for (std::size_t i = 0; i < un; ++i) {
        hold[i] = drives[i].read(master.feedback(i)).position;
        have_hold = true;
      }
    bool all_enabled = true;
    for (std::size_t i = 0; i < un; ++i) {
      cia402::DriveCommand c;
      c.request =
          have_hold ? cia402::DriveRequest::kOperationEnabled : cia402::DriveRequest::kDisabled;
      c.position = hold[i];
      drives[i].write(c, master.feedback(i), master.command(i));
      const auto fb = drives[i].read(master.feedback(i));
      all_enabled &= fb.state == cia402::PowerState::kOperationEnabled;
      last[i] = fb.position;
    }
    if (all_enabled) ++enabled_cycles;
    master.send_cycle(now);
  }
  EXPECT_GT(enabled_cycles, 400) << sim.err();
  // Held: every motor within 0.05 rad of where it started (the arm hangs in gravity, its motors
  // behind reducers and flexsplines).
  for (std::size_t i = 0; i < un; ++i) EXPECT_NEAR(last[i], hold[i], 0.05) << "axis " << i;
  // The gravity-loaded axes start with their flexsplines wound up (θ_m = i·G/K_H ≠ 0).
  EXPECT_GT(std::abs(hold[1]) + std::abs(hold[2]), 1e-4);
  kill(sim.pid(), SIGTERM);
  EXPECT_EQ(sim.wait_exit(5), 0);
  std::remove(file.c_str());
}

INSTANTIATE_TEST_SUITE_P(Robots, JointsimServesShippedArm,
                         ::testing::Values(ShippedArm{"arcwelder5", 26141},
                                           ShippedArm{"puma560", 26151}, ShippedArm{"yg1", 26161}),
                         [](const ::testing::TestParamInfo<ShippedArm>& p) {
                           return std::string(p.param.robot);
                         });

TEST(JointsimProcess, BadArgumentsExitWith2AndSayWhy) {
  struct Case {
    std::vector<std::string> args;
    const char* says;
  };
  const std::vector<Case> cases = {
      {{"--bogus"}, "unknown option '--bogus'"},
      {{}, "--config FILE is required"},
      {{"--config"}, "--config needs a value"},
      {{"--config", "/nonexistent.yaml"}, "/nonexistent.yaml"},
      {{"--config", kConfig, "--fault", "silent:node=9"}, "no node 9"},
      {{"--config", kConfig, "--fault", "bogus"}, "unknown fault 'bogus'"},
      {{"--config", kConfig, "--fault", "frame_delay:ms=1e9"},
       "jointsim: --fault frame_delay:ms=1e9: ms must be in (0, 1000], got 1e9"},
      {{"--config", kConfig, "--fault", "encoder_jump:node=1:counts=99999999999999"},
       "counts must be in [-2147483647, 2147483647] and not 0, got 99999999999999"},
      {{"--config", kConfig, "--bus", "udp://10.1.2.3:1?local=26120"}, "127.0.0.0/8"},
      {{"--config", kConfig, "--bus", "tcp://x"}, "tcp://x"},
      {{"--config", kConfig, "--cycle", "-1"}, "--cycle wants a positive number"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {kJointsim};
    args.insert(args.end(), c.args.begin(), c.args.end());
    Subprocess p;
    ASSERT_TRUE(p.start(args, jointd::test::Stdout::kInherit));
    EXPECT_EQ(p.wait_exit(10), 2) << c.says;
    EXPECT_NE(p.err().find(c.says), std::string::npos) << p.err();
  }
}

TEST(JointsimProcess, RealtimeModeServesAndStopsOnSigterm) {
  const int sim_port = 26131, client_port = 26132;
  Subprocess sim;
  ASSERT_TRUE(sim.start(
      {kJointsim, "--config", kConfig, "--bus", uri(client_port, sim_port), "--realtime"}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim.wait_for_stderr("jointsim: ready", 10)) << sim.err();
  auto bus = client_bus(sim_port, client_port);
  // The boot-up went out before we listened; ask for a heartbeat instead: set 0x1017 = 20 ms.
  canopen::SdoClient sdo(1, canopen::SdoTiming{200'000'000, 2});
  const std::uint8_t ms[2] = {20, 0};
  sdo.download(0x1017, 0, ms, mono_ns());
  int heartbeats = 0;
  std::int64_t first = -1, last = -1;
  const std::int64_t end = mono_ns() + 1'000'000'000;
  while (mono_ns() < end) {
    can::CanFrame f;
    while (sdo.poll(mono_ns(), &f)) bus->send(f);
    bus->flush();
    while (bus->receive(f, mono_ns()) == can::BusResult::kOk) {
      sdo.on_frame(f, mono_ns());
      if (f.id == 0x701) {
        ++heartbeats;
        if (first < 0) first = f.timestamp_ns;
        last = f.timestamp_ns;
      }
    }
    usleep(1000);
  }
  EXPECT_EQ(sdo.state(), canopen::SdoState::kDone);
  ASSERT_GT(heartbeats, 10) << sim.err();
  // Paced by the wall clock: heartbeats every 20 ms of wall time (receive stamps, ±25 %).
  const double period = static_cast<double>(last - first) * 1e-9 / (heartbeats - 1);
  EXPECT_NEAR(period, 0.020, 0.005);
  kill(sim.pid(), SIGTERM);
  EXPECT_EQ(sim.wait_exit(5), 0);
}

}  // namespace
}  // namespace jointd::rig

namespace jointd::rig {
namespace {

using test::run_command;

// An SDO upload over the bus in wall time (nullopt when it failed).
std::optional<std::uint32_t> upload(can::Bus& bus, std::uint8_t node, std::uint16_t index,
                                    std::uint8_t sub) {
  canopen::SdoClient sdo(node, canopen::SdoTiming{200'000'000, 2});
  sdo.upload(index, sub, mono_ns());
  const std::int64_t end = mono_ns() + 3'000'000'000;
  while (sdo.busy() && mono_ns() < end) {
    can::CanFrame f;
    while (sdo.poll(mono_ns(), &f)) bus.send(f);
    bus.flush();
    usleep(1000);
    while (bus.receive(f, mono_ns()) == can::BusResult::kOk) sdo.on_frame(f, mono_ns());
  }
  if (sdo.state() != canopen::SdoState::kDone) return std::nullopt;
  return sdo.data_u32();
}

TEST(JointsimProcess, ServesHydraulic2AsCia408Valves) {
  const std::string file = std::string(JOINTD_SOURCE_DIR) + "/config/robots/hydraulic2.yaml";
  const int sim_port = 26171, client_port = 26172;
  Subprocess sim;
  ASSERT_TRUE(sim.start({kJointsim, "--config", file, "--bus", uri(client_port, sim_port),
                         "--fault", "supply_loss:node=2:t=2.5"}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim.wait_for_stderr("jointsim: ready", 10)) << sim.err();
  EXPECT_NE(sim.err().find("serving nodes 1,2"), std::string::npos) << sim.err();
  auto raw = client_bus(sim_port, client_port);
  ASSERT_TRUE(raw);
  const std::string pcap = std::string(JOINTD_BINARY_DIR) + "/jointsim_hydraulic2.pcap";
  trace::TraceRecorder rec;
  {
    trace::TraceOptions o;
    o.pcap_path = pcap;
    std::string e;
    ASSERT_TRUE(rec.start(o, &e)) << e;
  }
  trace::TracingBus bus(*raw, rec);

  // The scan names both by profile 408 and device state (INIT: nobody has enabled them).
  {
    const auto found = scan(bus, {1, 2, 3});
    ASSERT_EQ(found.size(), 2u) << sim.err();
    for (const auto& e : found) {
      EXPECT_EQ(e.device_type, 0x00010198u);
      ASSERT_TRUE(e.has_status_word) << int(e.node);
      EXPECT_EQ(cia408::decode_status_word(e.status_word), cia408::DeviceState::kInit);
    }
  }

  // Boot from the robot file's canopen: section; the valves' settings are its valves[][].
  config::CanopenConfig cc = config::load_canopen(file);
  canopen::BusConfig cfg = cc.buses[0];
  boot_timeouts(cfg);
  {
    const std::string report = boot_all(cfg, bus);
    ASSERT_TRUE(report.empty()) << report << sim.err();
  }
  canopen::Master master(cfg, bus, 0.002);
  std::vector<cia408::Valve> valves;
  for (std::size_t i = 0; i < 2; ++i) {
    valves.emplace_back(*cc.valves[0][i]);
    std::string e;
    ASSERT_TRUE(valves[i].bind(master.slots(i), nullptr, &e)) << e;
  }
  // ACTIVE, then the lift's spool open 5 % for a while: its transducer reads it rising.
  double start_lift = 0, last_lift = 0;
  int active_cycles = 0;
  bool supply_emcy = false;
  cia408::DeviceState reach_state = cia408::DeviceState::kNotReady;
  test::CycleClock clock(2'000'000);
  int emcy_cycle = -1;  // when the supply EMCY came; the status follows within a few cycles
  for (int cycle = 0; cycle < 1500 && !(emcy_cycle >= 0 && cycle > emcy_cycle + 50); ++cycle) {
    const std::int64_t now = clock.wait();
    master.process_rx(now);
    const auto lift = valves[0].read(master.feedback(0));
    const bool active = lift.state == cia408::DeviceState::kActive;
    if (active && active_cycles++ == 0) start_lift = lift.position;
    const double spool = active && active_cycles < 300 ? 0.05 : 0.0;
    valves[0].write({cia408::ValveRequest::kActive, spool, 0}, master.feedback(0),
                    master.command(0));
    valves[1].write({cia408::ValveRequest::kActive, 0.0, 0}, master.feedback(1), master.command(1));
    reach_state = valves[1].read(master.feedback(1)).state;
    last_lift = lift.position;
    for (std::size_t k = 0; k < master.emcy_log_size(); ++k) {
      const auto& m = master.emcy_log(k);
      supply_emcy |= m.node == 2 && m.error_code == cia408::emcy_code::kSupplyPressure;
    }
    if (supply_emcy && emcy_cycle < 0) emcy_cycle = cycle;
    master.send_cycle(now);
  }
  EXPECT_GT(active_cycles, 300) << sim.err();
  EXPECT_GT(last_lift - start_lift, 0.005) << "the lift rose on 5 % spool";
  EXPECT_TRUE(supply_emcy) << "EMCY 0xFF01 from the reach's valve";
  EXPECT_EQ(reach_state, cia408::DeviceState::kFaultDisabled);

  // The master dies (nothing more sent): the lift's valve, watching its heartbeat (0.2 s),
  // puts the spool fail-safe (centre) in FAULT_DISABLED.
  const std::int64_t silent = mono_ns();
  std::optional<std::uint32_t> status;
  while (mono_ns() - silent < 3'000'000'000) {
    status = upload(bus, 1, 0x6041, 0);
    if (status && cia408::decode_status_word(static_cast<std::uint16_t>(*status)) ==
                      cia408::DeviceState::kFaultDisabled)
      break;
    usleep(20'000);
  }
  ASSERT_TRUE(status);
  EXPECT_EQ(cia408::decode_status_word(static_cast<std::uint16_t>(*status)),
            cia408::DeviceState::kFaultDisabled);
  EXPECT_GE(mono_ns() - silent, 150'000'000) << "not before the heartbeat timeout";
  // The spool then settles at its centre (its own dynamics, tens of ms).
  std::optional<std::uint32_t> spool;
  for (const std::int64_t end = mono_ns() + 2'000'000'000; mono_ns() < end;) {
    spool = upload(bus, 1, 0x6301, 1);
    if (spool && std::abs(static_cast<std::int16_t>(*spool)) < 16) break;
  }
  ASSERT_TRUE(spool);
  EXPECT_LT(std::abs(static_cast<std::int16_t>(*spool)), 16) << "spool centred (of 16384)";
  kill(sim.pid(), SIGTERM);
  EXPECT_EQ(sim.wait_exit(5), 0);
  rec.stop();
  EXPECT_EQ(rec.dropped(), 0u);

  // Wireshark's CANopen dissector reads the whole hydraulic boot and the cycles cleanly.
  int st = 0;
  run_command("command -v tshark >/dev/null 2>&1", &st);
  if (st != 0) GTEST_SKIP() << "tshark not installed (scripts/deps.sh installs it)";
  const std::string out = run_command("tshark -r '" + pcap +
                                          "' -d \"can.subdissector,canopen\" -T fields -e "
                                          "_ws.col.Protocol -e _ws.col.Info -e _ws.malformed 2>&1",
                                      &st);
  ASSERT_EQ(st, 0) << out.substr(0, 2000);
  EXPECT_EQ(out.find("Malformed"), std::string::npos) << out.substr(0, 4000);
  int pdo = 0, sdo = 0, sync = 0, emcy = 0, nmt = 0;
  for (std::size_t pos = 0; pos < out.size();) {
    const std::size_t nl = out.find('\n', pos);
    const std::string line = out.substr(pos, nl == std::string::npos ? nl : nl - pos);
    pos = nl == std::string::npos ? out.size() : nl + 1;
    pdo += line.find("PDO") != std::string::npos;
    sdo += line.find("SDO") != std::string::npos;
    sync += line.find("SYNC") != std::string::npos;
    emcy += line.find("EMCY") != std::string::npos;
    nmt += line.find("NMT:") != std::string::npos;
  }
  EXPECT_GT(pdo, 1000);
  EXPECT_GT(sdo, 40);
  EXPECT_GT(sync, 500);
  EXPECT_GE(emcy, 2) << "the supply loss and the heartbeat loss";
  EXPECT_GE(nmt, 2);
}

}  // namespace
}  // namespace jointd::rig
