// Named controllers (protocol/dds/presence.hpp, docs/dds.md "Named controllers"): two jointd, the
// PUMA 560 and the YG-1 on their in-process rigs, on one DDS domain, jointctl in other
// processes. Unnamed, status and enable refuse naming both; with --controller each gets only its
// own status and commands; `list` shows both; a third jointd taking a name already on the domain
// refuses to start, naming the other's host and pid; an unnamed stop reaches every one; clients
// that arrive together, while jointd re-announces itself to the first, are all answered.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <future>
#include <map>
#include <sstream>

#include "tests/daemon/dds/fake_port.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/last_json_line.hpp"
#include "tests/support/loop_priority.hpp"
#include "tools/json.hpp"

namespace jointd::test {
namespace {

const std::string kBin = std::string(JOINTD_BINARY_DIR) + "/bin/";

RunResult jointctl(std::vector<std::string> words, int domain) {
  std::vector<std::string> args{kBin + "jointctl"};
  args.insert(args.end(), words.begin(), words.end());
  args.insert(args.end(), {"--dds-domain", std::to_string(domain)});
  return run_program(args, 60);
}

std::vector<std::string> joint_names(const json::Value& status) {
  std::vector<std::string> names;
  if (const json::Value* j = json::find(status, "joints"))
    for (const json::Value& v : (*j)) names.push_back(v.at("name").get<std::string>());
  return names;
}

std::string state_of(const std::string& controller, int domain) {
  const RunResult r = jointctl({"status", "--controller", controller, "--timeout", "10"}, domain);
  const json::Value s = last_json_line(r.out);
  return s.contains("state") ? s.at("state").get<std::string>() : "status failed: " + r.err;
}

TEST(NamedControllersProcess, TwoArmsOnOneDomainAreToldApartAndANameIsTakenOnce) {
  const int domain = unique_domain();
  const std::vector<std::string> common{"--dds-domain", std::to_string(domain), "--duration",
                                        "120", "--rt-priority", kLoopPriority};
  Subprocess puma, yg1;
  std::vector<std::string> a{kBin + "jointd"};
  a.insert(a.end(), common.begin(), common.end());
  ASSERT_TRUE(puma.start(a, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(puma.wait_for_stderr("real-time thread", 30)) << puma.err();
  a.insert(a.end(), {"--config", "yg1", "--in-process-rig"});
  ASSERT_TRUE(yg1.start(a, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(yg1.wait_for_stderr("real-time thread", 30)) << yg1.err();
  EXPECT_NE(puma.err().find("controller puma560"), std::string::npos) << puma.err();
  EXPECT_NE(yg1.err().find("controller yg1"), std::string::npos) << yg1.err();

  // Unnamed: refused, naming both (and commanding neither).
  for (const char* command : {"status", "enable"}) {
    const RunResult r = jointctl({command, "--timeout", "10"}, domain);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("2 controllers answer"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("puma560 (robot puma560"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("yg1 (robot yg1"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--controller NAME"), std::string::npos) << r.err;
  }
  const RunResult l = jointctl({"list", "--timeout", "10"}, domain);
  ASSERT_EQ(l.exit_code, 0) << l.err;
  EXPECT_NE(l.out.find("\"name\":\"puma560\""), std::string::npos) << l.out;
  EXPECT_NE(l.out.find("\"name\":\"yg1\""), std::string::npos) << l.out;
  EXPECT_NE(l.out.find("\"pid\":" + std::to_string(yg1.pid())), std::string::npos) << l.out;

  // Named: each its own status (its own joints) ...
  RunResult r = jointctl({"status", "--controller", "puma560", "--timeout", "10"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> puma_joints = joint_names(last_json_line(r.out));
  r = jointctl({"status", "--controller", "yg1", "--timeout", "10"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> yg1_joints = joint_names(last_json_line(r.out));
  EXPECT_EQ(puma_joints.size(), 6u);
  EXPECT_NE(puma_joints, yg1_joints);
  EXPECT_FALSE(yg1_joints.empty());
  // ... and its own commands: enabling the YG-1 leaves the PUMA inactive.
  EXPECT_EQ(state_of("puma560", domain), "inactive");
  r = jointctl({"enable", "--controller", "yg1", "--timeout", "10"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(state_of("yg1", domain), "active");
  EXPECT_EQ(state_of("puma560", domain), "inactive");
  r = jointctl({"enable", "--controller", "puma560", "--timeout", "10"}, domain);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(state_of("puma560", domain), "active");

  // A name already on the domain: refused before booting, naming the holder's host and pid.
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  const RunResult third = run_program({kBin + "jointd", "--dds-domain", std::to_string(domain),
                                       "--name", "yg1", "--duration", "5", "--rt-priority", "0"},
                                      60);
  EXPECT_EQ(third.exit_code, 2) << third.err;
  EXPECT_NE(third.err.find("controller name yg1 is taken on DDS domain " + std::to_string(domain)),
            std::string::npos)
      << third.err;
  EXPECT_NE(third.err.find("host " + std::string(host) + ", pid " + std::to_string(yg1.pid())),
            std::string::npos)
      << third.err;
  EXPECT_EQ(third.err.find("booted"), std::string::npos) << third.err;
  // The holder goes on, alone with its name.
  EXPECT_EQ(state_of("yg1", domain), "active");
  // A third arm under a name of its own is welcome.
  Subprocess other;
  a = {kBin + "jointd", "--name", "puma-b"};
  a.insert(a.end(), common.begin(), common.end());
  ASSERT_TRUE(other.start(a, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(other.wait_for_stderr("real-time thread", 30)) << other.err();
  EXPECT_EQ(state_of("puma-b", domain), "inactive");

  // An operator's stop, unnamed: it reaches all three at once (no refusal for several), one ack
  // line each naming its controller; the inactive one refuses it (exit 1). Each journal has
  // exactly that command, by the id its ack line gives.
  r = jointctl({"stop", "--timeout", "10"}, domain);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  std::map<std::string, json::Value> acks;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const std::optional<json::Value> v = json::parse(line);
    ASSERT_TRUE(v && v->contains("controller")) << line;
    EXPECT_TRUE(acks.emplace(v->at("controller").get<std::string>(), *v).second) << r.out;
  }
  ASSERT_EQ(acks.size(), 3u) << r.out << r.err;
  const auto journal_line = [&](const std::string& controller) {
    const json::Value& ack = acks.at(controller);
    return "jointd: command " +
           std::to_string(ack.at("id").get<std::uint64_t>()) +
           (ack.at("accepted").get<bool>() ? " accepted" : " refused (wrong_state)");
  };
  EXPECT_TRUE(acks.at("puma560").at("accepted").get<bool>()) << r.out;
  EXPECT_TRUE(acks.at("yg1").at("accepted").get<bool>()) << r.out;
  EXPECT_EQ(acks.at("puma-b").at("code").get<std::string>(), "wrong_state") << r.out;
  EXPECT_TRUE(puma.wait_for_stderr(journal_line("puma560"), 10)) << puma.err();
  EXPECT_TRUE(yg1.wait_for_stderr(journal_line("yg1"), 10)) << yg1.err();
  EXPECT_TRUE(other.wait_for_stderr(journal_line("puma-b"), 10)) << other.err();
  // Named, only that one.
  r = jointctl({"stop", "--controller", "yg1", "--timeout", "10"}, domain);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_FALSE(last_json_line(r.out).contains("controller")) << r.out;

  for (Subprocess* c : {&puma, &yg1, &other}) {
    kill(c->pid(), SIGTERM);
    EXPECT_EQ(c->wait_exit(15), 0) << c->err();
  }
  EXPECT_NE(yg1.err().find("DDS: 3 commands received"), std::string::npos) << yg1.err();
  EXPECT_NE(puma.err().find("DDS: 2 commands received"), std::string::npos) << puma.err();
  EXPECT_NE(other.err().find("DDS: 1 commands received"), std::string::npos) << other.err();
}

// jointd re-announces itself over 250 ms after each newcomer (dds::Reannouncer): clients that
// discover it meanwhile — four at once, three times — must all be matched and answered.
TEST(NamedControllersProcess, ClientsArrivingTogetherAreAllAnswered) {
  const int domain = unique_domain();
  Subprocess puma;
  ASSERT_TRUE(puma.start({kBin + "jointd", "--dds-domain", std::to_string(domain), "--duration",
                          "120", "--rt-priority", kLoopPriority}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(puma.wait_for_stderr("real-time thread", 30)) << puma.err();
  for (int round = 0; round < 3; ++round) {
    std::vector<std::future<RunResult>> runs;
    for (int i = 0; i < 4; ++i)
      runs.push_back(std::async(std::launch::async, [&] {
        return jointctl({"status", "--controller", "puma560", "--timeout", "10"}, domain);
      }));
    for (auto& f : runs) {
      const RunResult r = f.get();
      EXPECT_EQ(r.exit_code, 0) << "round " << round << ": " << r.err;
      EXPECT_EQ(joint_names(last_json_line(r.out)).size(), 6u) << r.out;
    }
  }
  kill(puma.pid(), SIGTERM);
  EXPECT_EQ(puma.wait_exit(20), 0) << puma.err();
}

}  // namespace
}  // namespace jointd::test
