// tools/record_command (+ record_file, mcap_writer, plot_command): `jointctl record` against
// jointd on its in-process rig while the arm moves. Issue 16's must-show: 10 s at 250 Hz (the
// PUMA 560) and at 1 kHz (puma560_1khz, two buses) — every cycle in the file (rows = 10 s / period
// = last − first cycle + 1), read back by Python's csv module; the MCAP file read by @mcap/core
// (indexed and streamed); a trigger with pre-trigger samples; the plot drawn by matplotlib.
// Every wait is for a fact (a ready line, an ack, an event, the summary line).
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "protocol/dds/convert.hpp"
#include "tests/daemon/dds/fake_port.hpp"
#include "tests/support/dev_shm.hpp"
#include "tests/support/loop_priority.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/wall_clock.hpp"
#include "tools/dds_client.hpp"
#include "tools/json.hpp"

namespace jointd::test {
namespace {

using tools::Clock;
namespace fs = std::filesystem;

Clock::time_point in(double s) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

json::Value parse(const std::string& line) {
  auto v = json::parse(line, nullptr);
  return v ? *v : json::Value();
}

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("jointd_record_" + std::to_string(getpid()) + "_" + name))
      .string();
}

// Debian's python3 (python3-matplotlib lives there); the csv module is in every python3.
std::string python() { return access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3"; }

// Where scripts/test.sh installed @mcap/core (build/test-tools/node_modules), if it did.
std::string mcap_node_modules() {
  const std::string d = std::string(JOINTD_BINARY_DIR) + "/test-tools/node_modules";
  return fs::exists(d + "/@mcap/core") ? d : std::string();
}

struct Arm {
  int domain = unique_domain();
  Subprocess jointd;
  // `wrapper`: words run before jointd's own (jointd is exec'ed by them, keeping the pid).
  void start(const std::string& config, std::vector<std::string> wrapper = {}) {
    std::vector<std::string> args = std::move(wrapper);
    args.insert(args.end(), {std::string(JOINTD_PATH), "--dds-domain", std::to_string(domain),
                             "--rt-priority", kLoopPriority, "--duration", "300"});
    if (!config.empty()) {
      args.insert(args.end(), {"--config", config, "--in-process-rig"});
    }
    ASSERT_TRUE(jointd.start(args, jointd::test::Stdout::kInherit));
    ASSERT_TRUE(jointd.wait_for_stderr("real-time thread", 30)) << jointd.err();
  }
  ~Arm() {
    if (jointd.pid() > 0) {
      kill(jointd.pid(), SIGTERM);
      jointd.wait_exit(20);
    }
  }
  Subprocess jointctl(std::vector<std::string> words) const {
    words.insert(words.end(), {"--dds-domain", std::to_string(domain), "--timeout", "20"});
    return Subprocess(JOINTCTL_PATH, words);
  }
};

// Moves the arm back and forth (joints 1-3 by ±0.3 rad) until told to stop, each move to its
// motion_finished event. Gated: it enables, then waits for go() before the first move.
class Mover {
 public:
  // `controller`: jointd's name (its robot's), the partition of its topics.
  explicit Mover(int domain, bool gated = false, std::string controller = "puma560")
      : go_(!gated), thread_([this, domain, controller] { run(domain, controller); }) {}
  void go() { go_ = true; }
  ~Mover() {
    stop_ = true;
    thread_.join();
  }
  int moves() const { return moves_; }
  bool enabled() const { return enabled_; }

 private:
  void run(int domain, const std::string& controller) {
    dds::ParticipantOptions o;
    o.domain_id = domain;
    o.controller = controller;
    tools::DdsClient c(o);
    if (!c.wait_ready_for_commands(in(20))) return;
    protocol::Command cmd;
    cmd.kind = protocol::CommandKind::kEnable;
    cmd.id = tools::fresh_command_id();
    c.send(dds::to_msg(cmd));
    if (!c.wait_ack(cmd.id, in(10))) return;
    enabled_ = true;
    while (!go_ && !stop_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    for (double sign = 1; !stop_; sign = -sign) {
      protocol::Command m;
      m.kind = protocol::CommandKind::kMoveJoints;
      m.id = tools::fresh_command_id();
      m.dofs = 6;
      m.positions = {0.3 * sign, -0.2 * sign, 0.2 * sign, 0, 0, 0};
      c.send(dds::to_msg(m));
      const auto ack = c.wait_ack(m.id, in(10));
      if (!ack || !ack->accepted()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));  // still enabling: again
        continue;
      }
      jointd_msgs::Event e;
      while (!stop_) {
        if (!c.next_event(e, in(0.2))) continue;  // a slice: stop_ is looked at
        if (e.kind() == static_cast<std::uint8_t>(protocol::EventKind::kMotionFinished) &&
            e.command_id() == m.id)
          break;
      }
      ++moves_;
    }
  }
  std::atomic<bool> stop_{false};
  std::atomic<bool> go_;
  std::atomic<int> moves_{0};
  std::atomic<bool> enabled_{false};
  std::thread thread_;
};

struct Rate {
  const char* config;  // "" : jointd's default, the PUMA 560 at 250 Hz
  double period;
};

class RecordTenSeconds : public ::testing::TestWithParam<Rate> {};

TEST_P(RecordTenSeconds, EveryCycleIsInTheCsv) {
  Arm arm;
  arm.start(GetParam().config);
  const std::string csv = temp_path("ten.csv");
  Mover mover(arm.domain, false, *GetParam().config ? GetParam().config : "puma560");
  Subprocess rec = arm.jointctl({"record", "--output", csv, "--duration", "10"});
  const std::optional<std::string> line = rec.read_line(std::chrono::seconds(90));
  ASSERT_TRUE(line) << rec.finish("", std::chrono::seconds(5)).err;
  const auto r = rec.finish("", std::chrono::seconds(10));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  json::Value summary = parse(*line);
  const double expected = std::round(10.0 / GetParam().period);
  EXPECT_EQ(summary["samples"].get<double>(), expected) << *line;
  EXPECT_EQ(summary["missing_cycles"].get<double>(), 0) << *line;
  EXPECT_EQ(summary["gaps"].get<double>(), 0) << *line;
  EXPECT_EQ(summary["last_cycle"].get<double>() - summary["first_cycle"].get<double>() + 1, expected);
  EXPECT_EQ(summary["stopped_by"].get<std::string>(), "duration");

  const auto check = run_program(python(), {JOINTD_SOURCE_DIR "/tests/tools/check_record_csv.py", csv}, "",
                                 std::chrono::seconds(60));
  ASSERT_EQ(check.exit_code, 0) << check.err;
  json::Value c = parse(check.out);
  EXPECT_EQ(c["rows"].get<double>(), expected) << check.out.substr(0, 400);
  EXPECT_TRUE(c["consecutive"].get<bool>());
  EXPECT_EQ(c["last_cycle"].get<double>() - c["first_cycle"].get<double>() + 1, expected);
  EXPECT_EQ(c["first_cycle"].get<double>(), summary["first_cycle"].get<double>());
  EXPECT_TRUE(c["all_numbers"].get<bool>());
  EXPECT_EQ(c["first_time"].get<double>(), 0);
  EXPECT_GT(c["moving_rows"].get<double>(), expected / 4) << "the arm hardly moved";
  // 4 + 14 signals x 6 joints (7 joint, 5 motor) + latency, exec
  EXPECT_EQ(c["columns"].size(), 4u + 12u * 6u + 2u);
  EXPECT_GT(mover.moves(), 2);
  fs::remove(csv);
}

INSTANTIATE_TEST_SUITE_P(Rates, RecordTenSeconds,
                         ::testing::Values(Rate{"", 0.004}, Rate{"puma560_1khz", 0.001}),
                         [](const auto& p) {
                           return std::string(p.param.period == 0.001 ? "Puma1kHz" : "Puma250Hz");
                         });

TEST(Record, McapIsReadByAnIndependentReader) {
  const std::string modules = mcap_node_modules();
  if (modules.empty()) GTEST_SKIP() << "@mcap/core not installed (scripts/test.sh installs it into build/test-tools)";
  Arm arm;
  arm.start("");
  Mover mover(arm.domain);
  const std::string file = temp_path("two.mcap");
  const double started = wall_clock_s();
  Subprocess rec = arm.jointctl({"record", "--output", file, "--duration", "2", "--signals",
                                 "position,setpoint_position,following_error,j2.motor_torque_command,latency"});
  const std::optional<std::string> line = rec.read_line(std::chrono::seconds(60));
  ASSERT_TRUE(line);
  EXPECT_EQ(rec.finish("", std::chrono::seconds(10)).exit_code, 0);
  json::Value summary = parse(*line);
  EXPECT_EQ(summary["samples"].get<double>(), 500) << *line;
  setenv("NODE_PATH", modules.c_str(), 1);
  const auto check = run_program(access("/usr/bin/node", X_OK) == 0 ? "/usr/bin/node" : "/usr/local/bin/node", {JOINTD_SOURCE_DIR "/tests/tools/check_record_mcap.mjs", file}, "",
                                 std::chrono::seconds(60));
  ASSERT_EQ(check.exit_code, 0) << check.err;
  json::Value c = parse(check.out);
  EXPECT_EQ(c["messages"].get<double>(), 500) << check.out.substr(0, 600);
  EXPECT_EQ(c["streamed_messages"].get<double>(), 500);
  EXPECT_EQ(c["statistics_messages"].get<double>(), 500);
  EXPECT_TRUE(c["footer"].get<bool>());
  EXPECT_TRUE(c["consecutive"].get<bool>());
  // Log times are wall-clock times (Foxglove shows them as dates), on the rig's clock too.
  EXPECT_GT(c["first_log_time_s"].get<double>(), started - 1.0);
  EXPECT_LT(c["first_log_time_s"].get<double>(), wall_clock_s());
  EXPECT_EQ(c["first_cycle"].get<double>(), summary["first_cycle"].get<double>());
  EXPECT_EQ(json::dump(c["topics"]), "[\"/jointd/record\"]");
  EXPECT_EQ(json::dump(c["message_encodings"]), "[\"json\"]");
  EXPECT_EQ(json::dump(c["schema_encodings"]), "[\"jsonschema\"]");
  json::Value& m = c["first_message"];
  EXPECT_TRUE(m["joints"]["j3"]["following_error"].is_number()) << json::dump(m);
  EXPECT_TRUE(m["motors"]["j2"]["motor_torque_command"].is_number()) << json::dump(m);
  EXPECT_TRUE(m["motors"]["j1"].is_null()) << "only j2's motor signal was asked for";
  EXPECT_TRUE(m["loop"]["latency"].is_number());
  fs::remove(file);
}

// A trigger on the following error, with 0.2 s before it, until the move finishes; then plotted.
TEST(Record, TriggerKeepsWhatCameBeforeAndThePlotIsDrawn) {
  Arm arm;
  arm.start("");
  const std::string csv = temp_path("trigger.csv");
  Mover mover(arm.domain, true);
  while (!mover.enabled()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  Subprocess rec = arm.jointctl({"record", "--output", csv, "--trigger", "abs(j1.following_error)>0.0002",
                                 "--pre", "0.2", "--until", "finished"});
  ASSERT_TRUE(rec.wait_for_stderr("recording", std::chrono::seconds(30)));
  {
    // 0.3 s of loop time recorded before the move starts, so the 0.2 s before the trigger are there.
    dds::ParticipantOptions o;
    o.domain_id = arm.domain;
    o.controller = "puma560";  // jointd's name: the partition of its topics
    tools::DdsClient c(o);
    jointd_msgs::Status s;
    ASSERT_TRUE(c.next_status(s, in(20)));
    const std::int64_t from = s.stamp_ns();
    while (c.next_status(s, in(20)) && s.stamp_ns() - from < 300'000'000) {
    }
    ASSERT_GE(s.stamp_ns() - from, 300'000'000);
  }
  mover.go();
  const std::optional<std::string> line = rec.read_line(std::chrono::seconds(60));
  ASSERT_TRUE(line) << "moves: " << mover.moves() << ", enabled " << mover.enabled() << "; "
                    << rec.finish("", std::chrono::seconds(5)).err;
  EXPECT_EQ(rec.finish("", std::chrono::seconds(10)).exit_code, 0);
  json::Value summary = parse(*line);
  EXPECT_EQ(summary["stopped_by"].get<std::string>(), "finished") << *line;
  EXPECT_EQ(summary["missing_cycles"].get<double>(), 0);
  EXPECT_EQ(summary["first_cycle"].get<double>(), summary["trigger_cycle"].get<double>() - 50) << *line;
  const auto check = run_program(python(), {JOINTD_SOURCE_DIR "/tests/tools/check_record_csv.py", csv}, "",
                                 std::chrono::seconds(60));
  json::Value c = parse(check.out);
  EXPECT_NEAR(c["first_time"].get<double>(), -0.2, 1e-9);
  EXPECT_TRUE(c["consecutive"].get<bool>());

  for (const char* ext : {".png", ".svg"}) {
    const std::string out = temp_path(std::string("plot") + ext);
    Subprocess plot(JOINTCTL_PATH, {"plot", csv, "--output", out});
    const auto p = plot.finish("", std::chrono::seconds(120));
    if (p.exit_code == 2 && p.err.find("matplotlib") != std::string::npos)
      GTEST_SKIP() << "python3-matplotlib not installed (scripts/test.sh installs it)";
    ASSERT_EQ(p.exit_code, 0) << p.err;
    std::string bytes;
    if (FILE* f = std::fopen(out.c_str(), "rb")) {
      char buf[65536];
      for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes.append(buf, n);
      std::fclose(f);
    }
    if (std::string(ext) == ".png") {
      EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    } else {
      for (const char* title : {"j1: setpoint vs actual", "j6: following error", "j3: effort",
                                "time (s)", "setpoint", "actual"})
        EXPECT_NE(bytes.find(title), std::string::npos) << title;
    }
    fs::remove(out);
  }
  fs::remove(csv);
}

// One second recorded from outside: every cycle (250 Hz), no gaps.
void expect_one_second_recorded(const Arm& arm) {
  Subprocess rec =
      arm.jointctl({"record", "--output", temp_path("outside.csv"), "--duration", "1"});
  const std::optional<std::string> line = rec.read_line(std::chrono::seconds(60));
  const auto r = rec.finish("", std::chrono::seconds(10));
  ASSERT_TRUE(line) << r.err;
  EXPECT_EQ(r.exit_code, 0) << r.err;
  json::Value summary = parse(*line);
  EXPECT_EQ(summary["samples"].get<double>(), 250) << *line;
  EXPECT_EQ(summary["gaps"].get<double>(), 0) << *line;
  fs::remove(temp_path("outside.csv"));
}

// jointd as its systemd unit runs it, with a /dev of its own (PrivateDevices=yes): jointctl
// outside shares no /dev/shm with it, and records it all the same. (Fast DDS's default would
// have delivered jointd/record's bounded batches through a segment there: matched, and empty.)
TEST(Record, AJointdWithAPrivateDevShmIsRecordedFromOutside) {
  if (run_program("/usr/bin/unshare",
                  {"-m", "/bin/sh", "-c", "mount -t tmpfs jointd-private-shm /dev/shm"})
          .exit_code != 0)
    GTEST_SKIP()
        << "no mount namespace with a tmpfs of its own here (unshare -m and mount need root): the "
           "systemd unit's case untested";
  Arm arm;
  arm.start("", {"/usr/bin/unshare", "-m", "/bin/sh", "-c",
                 "mount -t tmpfs jointd-private-shm /dev/shm && exec \"$0\" \"$@\""});
  expect_one_second_recorded(arm);
}

// A kill -9 (or a crash) leaves nothing in /dev/shm: jointd shares no memory (docs/dds.md).
TEST(Record, AKilledJointdLeavesNothingInDevShm) {
  const std::set<std::string> before = fast_dds_shm_entries();
  Arm arm;
  arm.start("");
  expect_one_second_recorded(arm);
  ASSERT_EQ(kill(arm.jointd.pid(), SIGKILL), 0);
  arm.jointd.wait_exit(20);
  const std::set<std::string> added = added_since(before);
  EXPECT_TRUE(added.empty()) << "left in /dev/shm: " << *added.begin();
}

// A recording client that stops reading (suspended: Ctrl-Z) fills jointd/record's keep-all
// history within seconds; from then on jointd refuses batches, counts them, and the client,
// resumed, reports the gap. Nobody else waits for it: the status keeps coming and commands are
// answered (a blocked write had held both for everyone).
TEST(Record, AStoppedRecorderHoldsUpNeitherTheStatusNorTheAcks) {
  Arm arm;
  arm.start("puma560_1khz");  // 1 kHz: where a blocked write held up everything (250 Hz: part)
  // 20 s of the loop's time: the client, resumed, reads on past the gap to its end.
  Subprocess rec =
      arm.jointctl({"record", "--output", temp_path("stopped.csv"), "--duration", "20"});
  ASSERT_TRUE(rec.wait_for_stderr("recording", 30)) << rec.err();
  dds::ParticipantOptions o;
  o.domain_id = arm.domain;
  o.controller = "puma560_1khz";
  tools::DdsClient client(o);
  jointd_msgs::Status s;
  ASSERT_TRUE(client.next_status(s, in(20)));
  ASSERT_EQ(kill(rec.pid(), SIGSTOP), 0);
  // 256 batches of one flush period (20 ms) each: full after ~5 s of the loop's time.
  const std::int64_t stopped_at = s.stamp_ns();
  while (s.stamp_ns() < stopped_at + 11'000'000'000LL)
    ASSERT_TRUE(client.next_status(s, in(5)))
        << "no status " << (s.stamp_ns() - stopped_at) * 1e-9 << " s after the recorder stopped";
  // Now: 50 snapshots (0.2 s at the 250 Hz status rate) within 3 s, and a command answered.
  const auto until = in(3);
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(client.next_status(s, until)) << k << " of 50";
  ASSERT_TRUE(client.wait_ready_for_commands(in(10)));
  protocol::Command enable;
  enable.kind = protocol::CommandKind::kEnable;
  enable.id = tools::fresh_command_id();
  client.send(dds::to_msg(enable));
  EXPECT_TRUE(client.wait_ack(enable.id, in(3))) << "no ack while the recorder is stopped";
  // Resumed: the gap is in its summary, not silent.
  ASSERT_EQ(kill(rec.pid(), SIGCONT), 0);
  const std::optional<std::string> line = rec.read_line(std::chrono::seconds(60));
  ASSERT_TRUE(line) << rec.err();
  json::Value summary = parse(*line);
  EXPECT_GE(summary["gaps"].get<double>(), 1) << *line;
  EXPECT_GT(summary["missing_cycles"].get<double>(), 0) << *line;
  EXPECT_EQ(summary["stopped_by"].get<std::string>(), "duration") << *line;
  rec.finish("", std::chrono::seconds(10));
  fs::remove(temp_path("stopped.csv"));
}

TEST(Record, UsageErrorsNameTheArgument) {
  const auto run = [](std::vector<std::string> w) {
    return run_program(JOINTCTL_PATH, w, "", std::chrono::seconds(30));
  };
  auto r = run({"record", "--output", "x.txt"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--output x.txt: the format comes from the extension, .csv or .mcap"), std::string::npos) << r.err;
  r = run({"record", "--output", "x.csv", "--until", "later"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--until later: expected finished or fault"), std::string::npos) << r.err;
  r = run({"record", "--output", "x.csv", "--pre", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--pre needs --trigger"), std::string::npos) << r.err;
  r = run({"plot", "x.mcap"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("x.mcap: jointctl plot reads a record CSV"), std::string::npos) << r.err;
}

TEST(Record, UnknownSignalsAndTriggersAreRefusedWithTheNames) {
  Arm arm;
  arm.start("");
  auto r = arm.jointctl({"record", "--output", temp_path("x.csv"), "--signals", "position,torque"})
               .finish("", std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown signal 'torque'"), std::string::npos) << r.err;
  r = arm.jointctl({"record", "--output", temp_path("x.csv"), "--trigger", "j9.position>1"})
          .finish("", std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--trigger 'j9.position>1': signal 'j9.position': no joint called 'j9'"),
            std::string::npos) << r.err;
  r = arm.jointctl({"record", "--output", temp_path("x.csv"), "--trigger", "position>abc"})
          .finish("", std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'abc' is not a number"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace jointd::test
