// jointd as a program, driven by jointctl over DDS (loopback only, a domain of its own): the
// default arm (PUMA 560 on the in-process rig) and the PUMA served by jointsim in a third
// process over udp://127.0.0.1 — enable, move, refusals with reasons, SIGTERM; bad
// configurations and flags exit 2, a bus nobody answers exits 1 naming the nodes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "protocol/dds/convert.hpp"
#include "protocol/dds/participant.hpp"
#include "protocol/dds/topics.hpp"
#include "protocol/idl/ros2_joint_statePubSubTypes.h"
#include "tests/daemon/support/generated_arm.hpp"
#include "tests/drivers/support/free_port.hpp"
#include "tests/support/last_json_line.hpp"
#include "tests/support/loop_priority.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/wall_clock.hpp"
#include "tools/dds_client.hpp"
#include "tools/json.hpp"

namespace jointd::test {
namespace {

const std::string kBin = std::string(JOINTD_BINARY_DIR) + "/bin/";

// A DDS domain of this test process: each test (0..4) draws from its own range (ctest runs the
// tests in parallel processes), pid-derived so parallel runs of the suite rarely meet; all
// within 100..229 (232 is the last domain the RTPS port formula allows).
int domain_for(int test) {
  return 100 + 26 * test + getpid() % 26;
}

RunResult jointctl(const std::vector<std::string>& words, int domain) {
  std::vector<std::string> args{kBin + "jointctl"};
  args.insert(args.end(), words.begin(), words.end());
  args.push_back("--dds-domain");
  args.push_back(std::to_string(domain));
  return run_program(args, 60);
}

void move_and_check(int domain) {
  RunResult r = jointctl({"enable", "--timeout", "10"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  r = jointctl({"move", "--positions", "0.3,-0.2,0.25,0.1,-0.1,0.2", "--speed-scale", "0.5",
                "--wait", "--timeout", "20"},
               domain);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const json::Value done = last_json_line(r.out);
  const json::Value* q = json::find(done, "positions");
  ASSERT_TRUE(q && q->is_array()) << r.out;
  const double target[] = {0.3, -0.2, 0.25, 0.1, -0.1, 0.2};
  ASSERT_EQ((*q).size(), 6u);
  for (std::size_t j = 0; j < 6; ++j)
    EXPECT_NEAR((*q)[j].get<double>(), target[j], 2e-3) << "joint " << j + 1;
  // Refused with the reason, exit 1; nothing moved.
  r = jointctl({"move", "--positions", "0.3,-0.2,9,0.1,-0.1,0.2"}, domain);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("joint 3 (j3): target position 9 outside"), std::string::npos) << r.out;
  r = jointctl({"status", "--count", "1"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json::Value s = last_json_line(r.out);
  ASSERT_TRUE(s.contains("state"));
  EXPECT_EQ(s.at("state").get<std::string>(), "active");
}

// The wall-clock time (s) of the first rt/joint_states sample read as a ROS 2 node would, or
// NaN if none came within 10 s.
double joint_states_stamp_s(int domain) {
  namespace fdds = eprosima::fastdds::dds;
  dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "ros2_node";
  dds::ParticipantPtr p = dds::create_participant(o);
  fdds::TypeSupport type(new sensor_msgs::msg::dds_::JointState_PubSubType());
  type.register_type(p.get());
  fdds::Topic* t = p->create_topic(std::string(dds::kJointStatesTopic), type.get_type_name(),
                                   fdds::TOPIC_QOS_DEFAULT);
  fdds::DataReader* r = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)
                            ->create_datareader(t, dds::reader_qos(dds::TopicKind::kStreaming));
  sensor_msgs::msg::dds_::JointState_ js;
  fdds::SampleInfo si;
  for (const auto deadline = tools::Clock::now() + std::chrono::seconds(10);
       tools::Clock::now() < deadline;) {
    r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
    if (r->take_next_sample(&js, &si) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK &&
        si.valid_data) {
      const double stamp = js.header().stamp().sec() + 1e-9 * js.header().stamp().nanosec();
      p->delete_contained_entities();
      return stamp;
    }
  }
  p->delete_contained_entities();
  return std::nan("");
}

TEST(JointdProcess, DefaultArmMovesOnTheInProcessRigAndStopsOnSigterm) {
  const int domain = domain_for(0);
  Subprocess jd;
  ASSERT_TRUE(jd.start({kBin + "jointd", "--dds-domain", std::to_string(domain), "--duration",
                        "120", "--rt-priority", test::kLoopPriority}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(jd.wait_for_stderr("real-time thread", 20)) << jd.err();
  // The rig keeps its own time (from 0); rt/joint_states still carries the wall clock, as ROS 2
  // tools expect (it was the host's boot time plus the rig's seconds).
  const double before = wall_clock_s();
  const double stamp = joint_states_stamp_s(domain);
  EXPECT_GT(stamp, before - 1.0);
  EXPECT_LT(stamp, wall_clock_s() + 1.0);
  move_and_check(domain);
  kill(jd.pid(), SIGTERM);
  EXPECT_EQ(jd.wait_exit(10), 0) << jd.err();
  EXPECT_NE(jd.err().find("state active -> shutdown"), std::string::npos) << jd.err();
  EXPECT_NE(jd.err().find("motion finished"), std::string::npos) << jd.err();
  EXPECT_NE(jd.err().find("stopped after"), std::string::npos) << jd.err();
}

TEST(JointdProcess, MovesThePumaServedByJointsimOverUdpAndTracesTheBus) {
  const int domain = domain_for(1);
  const int sim_port = free_udp_port(), jd_port = free_udp_port();
  const std::string trace =
      std::string(JOINTD_BINARY_DIR) + "/jointd-test-" + std::to_string(getpid()) + ".pcap";
  Subprocess sim, jd;
  ASSERT_TRUE(sim.start(
      {kBin + "jointsim", "--config",
       std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml", "--bus",
       "udp://127.0.0.1:" + std::to_string(jd_port) + "?local=" + std::to_string(sim_port),
       "--realtime"}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim.wait_for_stderr("jointsim: ready", 20)) << sim.err();
  const double started = wall_clock_s();
  ASSERT_TRUE(
      jd.start({kBin + "jointd", "--config", "puma560", "--bus",
                "udp://127.0.0.1:" + std::to_string(sim_port) + "?local=" + std::to_string(jd_port),
                "--dds-domain", std::to_string(domain), "--can-trace", trace, "--rt-priority",
                test::kLoopPriority}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(jd.wait_for_stderr("real-time thread", 30)) << jd.err();
  move_and_check(domain);
  kill(jd.pid(), SIGINT);
  EXPECT_EQ(jd.wait_exit(10), 0) << jd.err();
  EXPECT_NE(jd.err().find("frames written to " + trace), std::string::npos) << jd.err();
  std::ifstream f(trace, std::ios::binary | std::ios::ate);
  ASSERT_TRUE(f.good());
  EXPECT_GT(static_cast<long>(f.tellg()), 24 + 1000 * 16);  // pcap header + many frames
  // Wall-clock frame times (the loop's clock is CLOCK_MONOTONIC: they were 1970's), by tshark.
  int st = 0;
  run_command("command -v tshark >/dev/null 2>&1", &st);
  if (st == 0) {
    const std::string first = run_command(
        "tshark -r '" + trace + "' -c 1 -T fields -e frame.time_epoch 2>/dev/null", &st);
    ASSERT_EQ(st, 0) << first;
    EXPECT_GT(std::atof(first.c_str()), started - 1.0) << first;
    EXPECT_LT(std::atof(first.c_str()), wall_clock_s()) << first;
  }
  std::remove(trace.c_str());
  kill(sim.pid(), SIGTERM);
  EXPECT_EQ(sim.wait_exit(10), 0);
}

// jointsim killed and started again: every node of the bus rebooted (heartbeats lost, then a
// boot-up from each). jointd keeps running; one reset-fault re-boots every node and enable brings
// the arm back to active — no restart of jointd.
TEST(JointdProcess, JointsimRestartedIsRecoveredByResetFaultAndEnable) {
  const int domain = domain_for(3);
  const int sim_port = free_udp_port(), jd_port = free_udp_port();
  const std::vector<std::string> sim_args = {
      kBin + "jointsim",
      "--config",
      std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml",
      "--bus",
      "udp://127.0.0.1:" + std::to_string(jd_port) + "?local=" + std::to_string(sim_port),
      "--realtime"};
  auto sim = std::make_unique<Subprocess>();
  ASSERT_TRUE(sim->start(sim_args, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim->wait_for_stderr("jointsim: ready", 20)) << sim->err();
  Subprocess jd;
  ASSERT_TRUE(
      jd.start({kBin + "jointd", "--config", "puma560", "--bus",
                "udp://127.0.0.1:" + std::to_string(sim_port) + "?local=" + std::to_string(jd_port),
                "--dds-domain", std::to_string(domain), "--rt-priority", test::kLoopPriority}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(jd.wait_for_stderr("real-time thread", 30)) << jd.err();
  RunResult r = jointctl({"enable", "--timeout", "10"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;

  kill(sim->pid(), SIGKILL);  // no goodbye on the bus
  sim->wait_exit(10);
  ASSERT_TRUE(jd.wait_for_stderr("fault communication", 10)) << jd.err();
  sim = std::make_unique<Subprocess>();
  ASSERT_TRUE(sim->start(sim_args, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim->wait_for_stderr("jointsim: ready", 20)) << sim->err();

  r = jointctl({"reset-fault", "--timeout", "20"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err << jd.err();
  r = jointctl({"enable", "--timeout", "10"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err << jd.err();
  r = jointctl({"status", "--count", "1"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json::Value st = last_json_line(r.out);
  ASSERT_TRUE(st.contains("state"));
  EXPECT_EQ(st.at("state").get<std::string>(), "active");
  jd.drain_stderr();
  EXPECT_NE(jd.err().find("fault communication cleared"), std::string::npos) << jd.err();
  for (int node = 1; node <= 6; ++node)
    EXPECT_NE(jd.err().find("node " + std::to_string(node) + " booted again, operational after"),
              std::string::npos)
        << node << jd.err();
  std::istringstream journal(jd.err());
  for (std::string line; std::getline(journal, line);)
    if (line.find("booted again") != std::string::npos || line.find("cleared") != std::string::npos)
      std::printf("%s\n", line.c_str());
  kill(jd.pid(), SIGTERM);
  EXPECT_EQ(jd.wait_exit(10), 0) << jd.err();
  EXPECT_EQ(jd.err().find("boot failed"), std::string::npos) << "booted once, at start";
  kill(sim->pid(), SIGTERM);
  EXPECT_EQ(sim->wait_exit(10), 0);
}

TEST(JointdProcess, BadConfigurationOrFlagsExit2AndSayWhere) {
  const std::string bad =
      std::string(JOINTD_BINARY_DIR) + "/jointd-bad-" + std::to_string(getpid()) + ".yaml";
  {
    std::ifstream in(std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::ofstream out(bad);
    out << text.str() << "safety:\n  following_eror: 0.1\n";
  }
  RunResult r = run_program({kBin + "jointd", "--config", bad, "--no-dds"}, 30);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("safety.following_eror"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("following_error"), std::string::npos) << r.err;  // the hint
  std::remove(bad.c_str());
  r = run_program({kBin + "jointd", "--dds-domain", "x"}, 10);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--dds-domain"), std::string::npos) << r.err;
  r = run_program({kBin + "jointd", "--frobnicate"}, 10);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << r.err;
}

// Every option's bad value is refused before anything starts: exit 2, a sentence naming the
// option and the value (a negative --duration used to mean "run forever").
TEST(JointdProcess, EveryBadOptionValueExits2NamingTheOptionAndTheValue) {
  const std::string puma = std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml";
  const struct {
    std::vector<std::string> words;
    std::string said;
  } cases[] = {
      {{"--duration", "-5"}, "--duration wants seconds >= 0, got -5"},
      {{"--duration", "nan"}, "--duration: expected a finite number, found 'nan'"},
      {{"--duration", "10s"}, "--duration: expected a finite number, found '10s'"},
      {{"--duration"}, "--duration needs a value"},
      {{"--rt-priority", "100"}, "--rt-priority wants an integer 0..99"},
      {{"--rt-priority", "-1"}, "got -1"},
      {{"--rt-priority", "1.5"}, "got 1.5"},
      {{"--cpu", "-1"}, "--cpu wants a CPU number 0.."},
      {{"--cpu", "4096"}, "got 4096"},
      {{"--dds-domain", "233"}, "--dds-domain wants an integer 0..232, got 233"},
      {{"--dds-domain", "3.5"}, "got 3.5"},
      {{"--dds-profile", "/nonexistent/profile.xml"},
       "--dds-profile /nonexistent/profile.xml: No such file or directory"},
      {{"--can-trace="}, "--can-trace needs a file name"},
      {{"--bus", "tcp://nowhere", "--config", puma}, "--bus 'tcp://nowhere': "},
      {{"--bus", "socketcan://can0"}, "--bus socketcan://can0 needs --config"},
      {{"--bus", "socketcan://can0", "--config", puma, "--in-process-rig"}, "contradict"},
      {{"--version", "--duration", "1"}, "--version takes no other options"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args{kBin + "jointd"};
    args.insert(args.end(), c.words.begin(), c.words.end());
    const RunResult r = run_program(args, 10);
    EXPECT_EQ(r.exit_code, 2) << c.words[0] << "\n" << r.err;
    EXPECT_NE(r.err.find("jointd: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.said), std::string::npos) << "wanted: " << c.said << "\n" << r.err;
    EXPECT_EQ(r.err.find("booted"), std::string::npos) << "started anyway: " << r.err;
  }
}

TEST(JointdProcess, VersionIsTheProjectVersion) {
  const RunResult r = run_program({kBin + "jointd", "--version"}, 10);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "jointd " JOINTD_VERSION "\n");
}

// --rt-priority 0 is no real-time scheduling, and the journal says that (not "SCHED_FIFO").
TEST(JointdProcess, RtPriorityZeroSaysNormalScheduling) {
  const RunResult r =
      run_program({kBin + "jointd", "--no-dds", "--rt-priority", "0", "--duration", "0.2"}, 60);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("real-time thread: normal scheduling (--rt-priority 0"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("SCHED_FIFO"), std::string::npos) << r.err;
}

// The 1 kHz PUMA file --check-config refuses (its bus over the 80 % ceiling) does not start
// either, on the in-process rig as on a real bus: exit 2, --check-config's sentence.
TEST(JointdProcess, AFileOverItsBusBudgetIsRefusedAtStartWithCheckConfigsSentence) {
  std::string text;
  {
    std::ifstream in(std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const std::string from = "cycle_rate: 250";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "cycle_rate: 1000");
  const std::string file =
      std::string(JOINTD_BINARY_DIR) + "/jointd-1khz-" + std::to_string(getpid()) + ".yaml";
  std::ofstream(file) << text;

  const RunResult check = run_program({kBin + "jointd", "--check-config", "--config", file}, 30);
  ASSERT_EQ(check.exit_code, 2) << check.out << check.err;
  const std::size_t at = check.err.find("bus can0: worst-case load");
  ASSERT_NE(at, std::string::npos) << check.err;
  const std::string sentence = check.err.substr(at, check.err.find('\n', at) - at);

  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--in-process-rig"}, std::vector<std::string>{}}) {
    std::vector<std::string> args{kBin + "jointd", "--config", file, "--no-dds", "--duration", "5"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = run_program(args, 30);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(sentence), std::string::npos) << "wanted: " << sentence << "\n" << r.err;
    EXPECT_EQ(r.err.find("booted"), std::string::npos) << r.err;
  }
  std::remove(file.c_str());
}

// A file whose canopen: bus is loopback:// starts the in-process rig (docs/controller.md), says
// where its plant came from, and boots; --check-config agrees. The same arm without canopen:
// is refused by both, with one sentence.
TEST(JointdProcess, ALoopbackBusInTheFileStartsTheInProcessRig) {
  const std::string arm = daemon::generate_arm(7).yaml;
  ASSERT_NE(arm.find("uri: loopback://"), std::string::npos);
  const std::string file =
      std::string(JOINTD_BINARY_DIR) + "/jointd-loopback-" + std::to_string(getpid()) + ".yaml";
  std::ofstream(file) << arm;
  const RunResult check = run_program({kBin + "jointd", "--check-config", "--config", file}, 30);
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("drives: served by the in-process rig"), std::string::npos) << check.out;
  const RunResult r =
      run_program({kBin + "jointd", "--config", file, "--no-dds", "--duration", "0.3"}, 30);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("in-process rig: no drives: plants: in the file; the rig derives"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("booted " + std::to_string(daemon::generate_arm(7).joints) + " drives"),
            std::string::npos)
      << r.err;

  std::ofstream(file) << arm.substr(0, arm.find("canopen:"));
  const RunResult no_bus = run_program({kBin + "jointd", "--check-config", "--config", file}, 30);
  const RunResult no_start = run_program({kBin + "jointd", "--config", file, "--no-dds"}, 30);
  for (const RunResult* x : {&no_bus, &no_start}) {
    EXPECT_EQ(x->exit_code, 2) << x->err;
    EXPECT_NE(x->err.find("canopen: expected a canopen: section"), std::string::npos) << x->err;
  }
  EXPECT_EQ(no_bus.out.find("configuration ok"), std::string::npos) << no_bus.out;
  std::remove(file.c_str());
}

// Journal lines for commands, plus the counts folded into "... and N more" lines.
std::uint64_t journal_outcomes(const std::string& err, std::uint64_t* lines) {
  std::istringstream in(err);
  std::string line;
  std::uint64_t n = 0;
  *lines = 0;
  const std::regex more(R"(^jointd: \.\.\. and (\d+) more )");
  std::smatch m;
  while (std::getline(in, line)) {
    if (line.rfind("jointd: command ", 0) == 0) {
      ++n;
      ++*lines;
    } else if (std::regex_search(line, m, more)) {
      n += std::stoull(m[1]);
    }
  }
  return n;
}

// A flood of 2000 commands from three clients, each with up to 8 unanswered (their writers keep
// 10, so DDS drops none): refused by the bridge (wrong shape) and by the loop (wrong state).
// Every command has exactly one ack, and its outcome in the journal — as a line, or counted in
// a "... and N more" line — and the journal stays short. Before, the bridge's refusals never
// reached the journal.
TEST(JointdProcess, EveryCommandOfAFloodHasItsOutcomeInTheJournal) {
  const int domain = domain_for(2);
  Subprocess jd;
  ASSERT_TRUE(jd.start({kBin + "jointd", "--dds-domain", std::to_string(domain), "--rt-priority",
                        test::kLoopPriority, "--duration", "120"}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(jd.wait_for_stderr("real-time thread", 20)) << jd.err();
  constexpr int kClients = 3, kOutstanding = 8, kCommands = 2000;
  std::vector<std::unique_ptr<tools::DdsClient>> clients;
  for (int k = 0; k < kClients; ++k) {
    dds::ParticipantOptions po;
    po.domain_id = domain;
    po.controller = "puma560";  // jointd's topics are in the partition of its name
    clients.push_back(std::make_unique<tools::DdsClient>(po));
  }
  for (auto& client : clients)
    ASSERT_TRUE(client->wait_ready_for_commands(tools::Clock::now() + std::chrono::seconds(20)));
  std::set<std::uint64_t> unanswered, answered;
  int outstanding[kClients] = {};
  std::map<std::uint64_t, int> sender;
  int sent = 0;
  const auto deadline = tools::Clock::now() + std::chrono::seconds(60);
  while ((sent < kCommands || !unanswered.empty()) && tools::Clock::now() < deadline) {
    for (int k = 0; k < kClients; ++k) {
      while (sent < kCommands && outstanding[k] < kOutstanding) {
        protocol::Command c;
        c.id = 1'000'000 + static_cast<std::uint64_t>(sent);
        const int i = sent++;
        c.kind = i % 3 == 0   ? protocol::CommandKind::kMoveJoints  // inactive: the loop refuses
                 : i % 3 == 1 ? protocol::CommandKind::kJog         // 2 values: the bridge refuses
                              : protocol::CommandKind::kStop;       // inactive: the loop refuses
        c.dofs = c.kind == protocol::CommandKind::kJog    ? 2
                 : c.kind == protocol::CommandKind::kStop ? 0
                                                          : 6;
        c.has_velocities = c.kind == protocol::CommandKind::kJog;
        clients[static_cast<std::size_t>(k)]->send(dds::to_msg(c));
        unanswered.insert(c.id);
        sender[c.id] = k;
        ++outstanding[k];
      }
    }
    // Every client's reader sees every ack; take them all, count each id once.
    for (auto& client : clients) {
      jointd_msgs::CommandAck a;
      while (client->next_ack(a, tools::Clock::now() + std::chrono::milliseconds(1))) {
        if (unanswered.erase(a.id()) == 0) continue;
        answered.insert(a.id());
        --outstanding[sender[a.id()]];
      }
    }
  }
  EXPECT_EQ(answered.size(), static_cast<std::size_t>(kCommands))
      << unanswered.size() << " commands without an ack";
  kill(jd.pid(), SIGTERM);
  ASSERT_EQ(jd.wait_exit(20), 0) << jd.err();

  const std::regex summary(
      R"(DDS: (\d+) commands received, (\d+) answered \((\d+) refused\), (\d+) still queued when the loop stopped; (\d+) outcomes in the journal)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(jd.err(), m, summary)) << jd.err().substr(jd.err().size() - 2000);
  EXPECT_EQ(std::stoull(m[1]), static_cast<std::uint64_t>(kCommands));  // received
  EXPECT_EQ(std::stoull(m[2]), static_cast<std::uint64_t>(kCommands));  // answered
  EXPECT_EQ(std::stoull(m[3]), static_cast<std::uint64_t>(kCommands));  // all refused
  EXPECT_EQ(std::stoull(m[4]), 0u);
  EXPECT_EQ(std::stoull(m[5]), static_cast<std::uint64_t>(kCommands));
  std::uint64_t lines = 0;
  EXPECT_EQ(journal_outcomes(jd.err(), &lines), static_cast<std::uint64_t>(kCommands)) << jd.err();
  EXPECT_LT(lines, static_cast<std::uint64_t>(kCommands) / 4) << "the flood was not folded";
  EXPECT_NE(jd.err().find("more refusals of kind bad_shape"), std::string::npos) << jd.err();
  EXPECT_NE(jd.err().find("more refusals of kind wrong_state"), std::string::npos) << jd.err();
}

// The rig time (s) of jointsim's first --drive-states line matching `pattern` (its first
// group is more text to return in *rest), or NaN.
double sim_line(const std::string& err, const std::string& pattern, std::smatch* m = nullptr) {
  const std::regex re("jointsim: t=([0-9.]+) " + pattern);
  std::smatch found;
  if (!std::regex_search(err, found, re)) return std::nan("");
  if (m) *m = found;
  return std::stod(found[1]);
}

// Host death: jointd SIGKILLed mid-move (no stop, no disable, nothing more on the bus). Every
// drive in jointsim stops by itself: its heartbeat consumer (0x1016:1, the file's
// master_timeout, 0.2 s) times out, the drive's 0x6007 reaction faults it and the fault
// reaction brings the motor to rest — observed from jointsim's side (--drive-states), in rig
// time, each line waited for with a deadline.
TEST(JointdProcess, EveryDriveStopsByItselfWhenJointdIsKilledMidMove) {
  const int domain = domain_for(3);
  const int sim_port = free_udp_port(), jd_port = free_udp_port();
  Subprocess sim, jd;
  ASSERT_TRUE(sim.start(
      {kBin + "jointsim", "--config",
       std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml", "--bus",
       "udp://127.0.0.1:" + std::to_string(jd_port) + "?local=" + std::to_string(sim_port),
       "--realtime", "--drive-states"}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim.wait_for_stderr("jointsim: ready", 20)) << sim.err();
  ASSERT_TRUE(
      jd.start({kBin + "jointd", "--config", "puma560", "--bus",
                "udp://127.0.0.1:" + std::to_string(sim_port) + "?local=" + std::to_string(jd_port),
                "--dds-domain", std::to_string(domain), "--rt-priority", test::kLoopPriority}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(jd.wait_for_stderr("real-time thread", 30)) << jd.err();
  RunResult r = jointctl({"enable", "--timeout", "10"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  r = jointctl({"move", "--positions", "1.5,-1.2,1.5,2.0,-1.2,3.0", "--speed-scale", "0.5"},
               domain);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (int node = 1; node <= 6; ++node)
    ASSERT_TRUE(sim.wait_for_stderr("node " + std::to_string(node) + " moving", 10))
        << "node " << node << " never moved\n"
        << sim.err();
  const std::size_t before = sim.err().size();
  ASSERT_EQ(sim.err().find("master lost"), std::string::npos) << sim.err();
  kill(jd.pid(), SIGKILL);
  EXPECT_EQ(jd.wait_exit(5), -1);  // killed, not exited
  for (int node = 1; node <= 6; ++node) {
    const std::string id = "node " + std::to_string(node) + " ";
    // The drive's fault reaction has ended once it reports fault.
    ASSERT_TRUE(sim.wait_for_stderr(id + "fault reaction active -> fault", 5, before))
        << sim.err().substr(before);
    const std::string after = sim.err().substr(before);
    std::smatch m;
    const double lost =
        sim_line(after, id + R"(master lost, last heard t=([0-9.]+) \(timeout ([0-9.]+) s\))", &m);
    ASSERT_FALSE(std::isnan(lost)) << after;
    const double heard = std::stod(m[2]), timeout = std::stod(m[3]);
    const double reacted = sim_line(after, id + "operation enabled -> fault reaction active");
    EXPECT_NEAR(timeout, 0.2, 1e-9) << "the file's master_timeout";
    // The consumer fires at its timeout after the last heartbeat (jointd's every 10 ms; the
    // rig checks every 0.5 ms step) and the drive leaves operation enabled at once.
    EXPECT_LE(lost - heard, timeout + 0.005) << id;
    EXPECT_GE(lost - heard, timeout - 0.005) << id;
    ASSERT_FALSE(std::isnan(reacted)) << after;
    EXPECT_LE(std::abs(reacted - lost), 0.002) << id;
    // The motor's last "at rest" after the kill, with nothing moving after it. With no RPDO
    // coming the drive holds its last target (an abrupt stop: the flexspline rings), so most
    // are at rest before the consumer fires; the fault reaction then ramps out what is left:
    // at rest within the heartbeat time plus 0.1 s.
    double rest = std::nan(""), moved = -1;
    const std::regex line(R"(jointsim: t=([0-9.]+) )" + id + "(at rest|moving)");
    for (std::sregex_iterator it(after.begin(), after.end(), line), end; it != end; ++it) {
      if ((*it)[2] == "at rest")
        rest = std::stod((*it)[1]);
      else
        moved = std::stod((*it)[1]);
    }
    ASSERT_FALSE(std::isnan(rest)) << id << "never at rest\n" << after;
    EXPECT_LT(moved, rest) << id << "moving again after it stopped\n" << after;
    EXPECT_LE(rest - heard, timeout + 0.1)
        << id << "not at rest within the heartbeat time + 0.1 s\n"
        << after;
    std::printf("%sheartbeat lost %.4f s and at rest %.4f s after the last heartbeat\n", id.c_str(),
                lost - heard, rest - heard);
  }
  kill(sim.pid(), SIGTERM);
  EXPECT_EQ(sim.wait_exit(10), 0);
}

// A jog whose client dies: jointd on its in-process rig, `jointctl jog` renewing the jog every
// 50 ms, then SIGKILL to jointctl (no stop sent). The deadman (controller.jog_timeout, 0.2 s)
// stops the arm on its path: the status says at rest, state active, within 0.2 s plus the stop
// plus DDS's delivery — and it was jogging before. Waited for on the status topic, no sleeps.
TEST(JointdProcess, AJogWhoseClientIsKilledStopsWithinTheDeadman) {
  const int domain = domain_for(4);
  Subprocess jd;
  ASSERT_TRUE(jd.start({kBin + "jointd", "--dds-domain", std::to_string(domain), "--duration",
                        "120", "--rt-priority", test::kLoopPriority}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(jd.wait_for_stderr("real-time thread", 20)) << jd.err();
  RunResult r = jointctl({"enable", "--timeout", "10"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  dds::ParticipantOptions po;
  po.domain_id = domain;
  po.controller = "puma560";  // jointd's topics are in the partition of its name
  tools::DdsClient client(po);
  ASSERT_TRUE(client.wait_info(tools::Clock::now() + std::chrono::seconds(20)));
  Subprocess jog;
  ASSERT_TRUE(jog.start({kBin + "jointctl", "jog", "--velocities", "0.5,0,0,0,0,0", "--dds-domain",
                         std::to_string(domain), "--timeout", "10"}, jointd::test::Stdout::kInherit));
  const auto state_of = [](const jointd_msgs::Status& st) {
    return static_cast<protocol::ControllerState>(st.state());
  };
  const auto motion_of = [](const jointd_msgs::Status& st) {
    return static_cast<protocol::MotionState>(st.motion());
  };
  jointd_msgs::Status st;
  // Jogging at speed (the setpoint has reached 0.5 rad/s), for a while (1 s of renewals).
  bool jogging = false;
  tools::Clock::time_point at_speed{};
  const auto deadline = tools::Clock::now() + std::chrono::seconds(30);
  while (tools::Clock::now() < deadline && client.next_status(st, deadline)) {
    const bool fast = motion_of(st) == protocol::MotionState::kJogging && !st.joints().empty() &&
                      std::abs(st.joints()[0].setpoint_velocity() - 0.5) < 1e-9;
    if (fast && !jogging) at_speed = tools::Clock::now();
    jogging = fast;
    if (jogging && tools::Clock::now() - at_speed > std::chrono::seconds(1)) break;
  }
  ASSERT_TRUE(jogging) << "never jogging at 0.5 rad/s; jointctl: " << jog.err();
  EXPECT_EQ(state_of(st), protocol::ControllerState::kActive);
  EXPECT_GT(st.joints()[0].velocity(), 0.4) << "the arm itself moving";
  const double moving_at = st.joints()[0].position();
  kill(jog.pid(), SIGKILL);
  const auto killed = tools::Clock::now();
  EXPECT_EQ(jog.wait_exit(5), -1);  // killed: no stop sent
  bool rest = false;
  const auto stop_deadline = killed + std::chrono::seconds(5);
  while (!rest && client.next_status(st, stop_deadline))
    rest = state_of(st) == protocol::ControllerState::kActive &&
           motion_of(st) == protocol::MotionState::kIdle &&
           std::abs(st.joints()[0].velocity()) < 0.01;
  const double elapsed = std::chrono::duration<double>(tools::Clock::now() - killed).count();
  ASSERT_TRUE(rest) << "not at rest 5 s after the jog client was killed: state " << int(st.state())
                    << " motion " << int(st.motion());
  // The deadman 0.2 s; the stop on the path from 0.5 rad/s at j1's 5 rad/s², 50 rad/s³: 0.2 s;
  // DDS and the status period: 0.3 s.
  EXPECT_LT(elapsed, 0.2 + 0.2 + 0.3);
  EXPECT_GT(st.joints()[0].position(), moving_at);  // it went on a little, then stopped
  std::printf("at rest, active, %.3f s after the jog client was killed\n", elapsed);
  // Still active and at rest a moment later (nothing else happened).
  ASSERT_TRUE(client.next_status(st, tools::Clock::now() + std::chrono::seconds(2)));
  EXPECT_EQ(state_of(st), protocol::ControllerState::kActive);
  kill(jd.pid(), SIGTERM);
  EXPECT_EQ(jd.wait_exit(10), 0) << jd.err();
  EXPECT_NE(jd.err().find("state stopping -> active"), std::string::npos) << jd.err();
  EXPECT_EQ(jd.err().find("fault"), std::string::npos) << jd.err();
}

// jointctl canopen on the bus jointd holds (jointsim over UDP). Before jointd starts, the
// jointsim drives answer SDO at "1018:4" (hex index: 0x1018 sub 4, the serial = node id). With
// jointd holding the port, monitor and scan listen as read-only taps through jointd while it
// moves the arm to target; sdo is refused with the reason (exit 1, not a usage error).
TEST(JointdProcess, JointctlTapsTheBusJointdHoldsWithoutDisturbingIt) {
  const int domain = domain_for(0);
  const int sim_port = free_udp_port(), jd_port = free_udp_port();
  const std::string jd_uri =
      "udp://127.0.0.1:" + std::to_string(sim_port) + "?local=" + std::to_string(jd_port);
  const std::string log =
      std::string(JOINTD_BINARY_DIR) + "/jointd-tap-" + std::to_string(getpid()) + ".log";
  const std::string canopen = kBin + "jointctl";
  Subprocess sim, jd, monitor;
  ASSERT_TRUE(sim.start(
      {kBin + "jointsim", "--config",
       std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml", "--bus",
       "udp://127.0.0.1:" + std::to_string(jd_port) + "?local=" + std::to_string(sim_port),
       "--realtime"}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim.wait_for_stderr("jointsim: ready", 20)) << sim.err();
  RunResult r =
      run_program({canopen, "canopen", "sdo", "read", "3", "1018:4", "--json", "--bus", jd_uri});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json::Value serial = last_json_line(r.out);
  EXPECT_EQ(serial.at("index").get<std::string>(), "0x1018") << r.out;
  EXPECT_EQ(serial.at("sub").get<double>(), 4) << r.out;
  EXPECT_EQ(serial.at("value").get<double>(), 3) << "jointsim's serial number is the node id";
  r = run_program({canopen, "canopen", "sdo", "read", "3", "4120", "--bus", jd_uri});
  EXPECT_EQ(r.exit_code, 1) << "0x4120, not decimal 4120 = 0x1018: no such object";
  EXPECT_NE(r.err.find("0x4120:0: SDO abort 0x06020000"), std::string::npos) << r.err;

  ASSERT_TRUE(jd.start({kBin + "jointd", "--config", "puma560", "--bus", jd_uri, "--dds-domain",
                        std::to_string(domain), "--rt-priority", test::kLoopPriority}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(jd.wait_for_stderr("real-time thread", 30)) << jd.err();
  ASSERT_TRUE(monitor.start({"/bin/sh", "-c",
                             "exec " + canopen + " canopen monitor --bus '" + jd_uri +
                                 "' --duration 60 --trace " + log + " >/dev/null"}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(monitor.wait_for_stderr("listening as a read-only tap", 10)) << monitor.err();
  move_and_check(domain);  // enable, a move that ends on target, a refusal: all undisturbed
  r = run_program({canopen, "canopen", "scan", "--json", "--listen", "0.5", "--bus", jd_uri});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const json::Value scan = last_json_line(r.out);
  ASSERT_TRUE(scan.contains("nodes")) << r.out;
  // The six drives, by heartbeat and TPDO, and jointd itself: the master's heartbeat (node 127).
  const auto& nodes = scan.at("nodes");
  ASSERT_EQ(nodes.size(), 7u) << r.out;
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(nodes[i].at("node").get<double>(), i < 6 ? i + 1.0 : 127.0) << r.out;
    EXPECT_EQ(nodes[i].at("nmt").get<std::string>(), "operational") << r.out;
    EXPECT_EQ(nodes[i].contains("heard"), i < 6) << r.out;
  }
  r = run_program({canopen, "canopen", "sdo", "read", "3", "1018:4", "--bus", jd_uri});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("has to send"), std::string::npos) << r.err;
  kill(monitor.pid(), SIGINT);
  EXPECT_EQ(monitor.wait_exit(10), 0) << monitor.err();
  // Both directions through the tap: jointd's SYNC and RPDOs, the drives' TPDOs and heartbeats.
  std::ifstream in(log);
  std::map<std::string, int> by_id;
  std::string line;
  const std::regex frame(R"( ([0-9A-F]{3})#)");
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, frame)) ++by_id[m[1].str()];
  EXPECT_GT(by_id["080"], 100) << "SYNC from jointd";
  EXPECT_GT(by_id["203"], 100) << "RPDO1 to node 3, from jointd";
  EXPECT_GT(by_id["183"], 100) << "TPDO1 of node 3, from jointsim";
  EXPECT_GT(by_id["703"], 5) << "heartbeats of node 3";
  std::remove(log.c_str());
  kill(jd.pid(), SIGTERM);
  EXPECT_EQ(jd.wait_exit(10), 0) << jd.err();
  EXPECT_EQ(jd.err().find("fault"), std::string::npos) << jd.err();
}

}  // namespace
}  // namespace jointd::test

namespace jointd::test {
namespace {

// A shipped arm's file with its buses on free UDP ports (jointd's end as the file says;
// jointsim serves the mirror of each).
std::string on_free_ports(const std::string& robot) {
  std::ifstream in(std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + robot + ".yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::regex uri(R"(uri: udp://127\.0\.0\.1:\d+\?local=\d+)");
  std::string out;
  std::sregex_iterator it(text.begin(), text.end(), uri), end;
  std::size_t at = 0;
  for (; it != end; ++it) {
    out += text.substr(at, static_cast<std::size_t>(it->position()) - at);
    const int sim = free_udp_port(), jd = free_udp_port();
    // Across processes on these shared cores a wake-up can be a few ms late: the move's
    // accuracy is what is tested here, not the TPDO timeout (3 SYNCs = 3 ms at 1 kHz), so the
    // bus allows 25 SYNCs as the interop test does (a 2.7 ms late wake faulted the 1 kHz run).
    out += "uri: udp://127.0.0.1:" + std::to_string(sim) + "?local=" + std::to_string(jd) +
           "\n      tpdo_timeout_syncs: 25";
    at = static_cast<std::size_t>(it->position() + it->length());
  }
  out += text.substr(at);
  const std::string file = std::string(JOINTD_BINARY_DIR) + "/jointsim-" + robot + "-" +
                           std::to_string(getpid()) + ".yaml";
  std::ofstream(file) << out;
  return file;
}

// The numbers after `key` on the line that has it ("1,2,3" or "12 overruns").
std::vector<double> numbers_after(const std::string& text, const std::string& key) {
  std::vector<double> v;
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return v;
  std::istringstream line(text.substr(at + key.size(), text.find('\n', at) - at - key.size()));
  std::string item;
  while (std::getline(line, item, ',')) v.push_back(std::stod(item));
  return v;
}

struct UdpArm {
  const char* robot;
  bool realtime;  // jointsim paced by its own clock, else locked to the SYNCs
};

class ServedOverUdp : public ::testing::TestWithParam<UdpArm> {};

// The PUMA 560 at 250 Hz on one bus and at 1 kHz on two (puma560_1khz: three drives each),
// served by jointsim over UDP: a move ends on the target in the rig's TRUE joint angles (the
// plant's, printed by jointsim when it stops) as closely at 1 kHz as at 250 Hz. Every wait is
// for a fact: jointsim ready, jointd's real-time thread, the move's end, the arm at rest.
TEST_P(ServedOverUdp, AMoveEndsOnTheTargetInTheRigsTrueAngles) {
  const UdpArm p = GetParam();
  const int domain = domain_for(1);
  const std::string file = on_free_ports(p.robot);
  Subprocess sim, jd;
  std::vector<std::string> sim_args{kBin + "jointsim", "--config", file};
  if (p.realtime) sim_args.push_back("--realtime");
  ASSERT_TRUE(sim.start(sim_args, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim.wait_for_stderr("jointsim: ready", 20)) << sim.err();
  // A name of its own: the other tests of this domain range may run a PUMA at the same time.
  const std::string name = std::string(p.robot) + "-udp-" + std::to_string(getpid());
  ASSERT_TRUE(jd.start({kBin + "jointd", "--config", file, "--dds-domain", std::to_string(domain),
                        "--name", name, "--rt-priority", test::kLoopPriority}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(jd.wait_for_stderr("real-time thread", 30)) << jd.err();
  RunResult r = jointctl({"enable", "--timeout", "10", "--controller", name}, domain);
  jd.drain_stderr();
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err << jd.err();
  const std::vector<double> target{0.3, -0.2, 0.25, 0.1, -0.1, 0.2};
  r = jointctl({"move", "--positions", "0.3,-0.2,0.25,0.1,-0.1,0.2", "--speed-scale", "0.5",
                "--wait", "--timeout", "20", "--controller", name},
               domain);
  jd.drain_stderr();
  sim.drain_stderr();
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err << jd.err() << sim.err();
  // At rest on the target: every joint's following error below 0.1 mrad in one snapshot.
  {
    dds::ParticipantOptions o;
    o.domain_id = domain;
    o.controller = name;
    tools::DdsClient client(o);
    const auto deadline = tools::Clock::now() + std::chrono::seconds(20);
    jointd_msgs::Status s;
    bool rest = false;
    while (!rest && client.next_status(s, deadline)) {
      rest = s.joints().size() == 6;
      for (const auto& j : s.joints())
        rest = rest && std::abs(j.following_error()) < 1e-4 && std::abs(j.velocity()) < 1e-3;
    }
    ASSERT_TRUE(rest) << "the arm did not come to rest";
  }
  kill(sim.pid(), SIGTERM);
  ASSERT_EQ(sim.wait_exit(10), 0) << sim.err();
  const std::vector<double> truth = numbers_after(sim.err(), "jointsim: true joint positions ");
  ASSERT_EQ(truth.size(), 6u) << sim.err();
  double worst = 0;
  for (std::size_t j = 0; j < 6; ++j) worst = std::max(worst, std::abs(truth[j] - target[j]));
  kill(jd.pid(), SIGTERM);
  EXPECT_EQ(jd.wait_exit(10), 0) << jd.err();
  // What the cycles were: jointsim's late (a bus' SYNC missing), jointd's overruns and latency.
  const std::size_t at = jd.err().find("stopped after");
  const std::size_t sim_at = sim.err().find("jointsim: stopped");
  std::printf("%s %s: true end error %.3g rad; %s; %s\n", p.robot,
              p.realtime ? "realtime" : "virtual time", worst,
              at == std::string::npos ? "?" : jd.err().substr(at, jd.err().find('\n', at) - at).c_str(),
              sim_at == std::string::npos
                  ? "?"
                  : sim.err().substr(sim_at, sim.err().find('\n', sim_at) - sim_at).c_str());
  EXPECT_LT(worst, 1e-3) << "the rig's true angles off the target";
  std::remove(file.c_str());
}

INSTANTIATE_TEST_SUITE_P(
    Puma, ServedOverUdp,
    // jointsim --realtime at 1 kHz is left out: on this shared 2-core machine its own clock
    // overran 43-102 times in 2.9 s and one start in five faulted (docs/jointsim.md).
    ::testing::Values(UdpArm{"puma560", false}, UdpArm{"puma560_1khz", false}),
    [](const auto& i) {
      return std::string(i.param.robot == std::string("puma560") ? "At250Hz" : "At1kHz") +
             (i.param.realtime ? "Realtime" : "VirtualTime");
    });

}  // namespace
}  // namespace jointd::test
