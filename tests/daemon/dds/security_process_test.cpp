// DDS Security end to end (protocol/dds/security.hpp, docs/dds.md "Secured"): jointd secured with
// the test bench of scripts/security-init.sh, jointctl in other processes with each identity,
// over loopback. An operator enables and moves; an observer reads status but its command is
// refused and never executed; a participant without a certificate, or with one of another CA,
// sees no jointd topic and cannot command; files that are tampered with, unsigned, missing or
// readable by others refuse the start (exit 2, the file named); a capture of a secured move holds
// none of the move's joint values, where the same unsecured move shows them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <mutex>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/builtin/data/ReaderProxyData.h>

#include "protocol/dds/participant.hpp"
#include "protocol/dds/security.hpp"
#include "tests/daemon/dds/fake_port.hpp"
#include "tests/daemon/dds/test_pki.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/last_json_line.hpp"
#include "tests/support/loop_priority.hpp"
#include "tools/json.hpp"

namespace jointd::test {
namespace {

namespace fs = std::filesystem;
const std::string kBin = std::string(JOINTD_BINARY_DIR) + "/bin/";

RunResult jointctl(std::vector<std::string> words, int domain, const std::string& identity = "") {
  std::vector<std::string> args{kBin + "jointctl"};
  args.insert(args.end(), words.begin(), words.end());
  args.insert(args.end(), {"--dds-domain", std::to_string(domain)});
  if (!identity.empty()) args.insert(args.end(), {"--security", identity});
  return run_program(args, 60);
}

// jointd on the in-process PUMA, secured with `identity` (none: unsecured), up to its loop.
void start_jointd(Subprocess& jd, int domain, const std::string& identity) {
  std::vector<std::string> args{kBin + "jointd", "--dds-domain", std::to_string(domain),
                                "--duration", "120", "--rt-priority", kLoopPriority};
  if (!identity.empty()) args.insert(args.end(), {"--security", identity});
  ASSERT_TRUE(jd.start(args, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(jd.wait_for_stderr("real-time thread", 30)) << jd.err();
}

std::string state_of(int domain, const std::string& identity) {
  const RunResult r = jointctl({"status", "--timeout", "10"}, domain, identity);
  if (r.exit_code != 0) return "status failed: " + r.err;
  const json::Value s = last_json_line(r.out);
  return s.contains("state") ? s.at("state").get<std::string>() : "no state in " + r.out;
}

const double kTarget[] = {0.3141, -0.2718, 0.1414, 0.1732, -0.2236, 0.2449};
const char* kTargetText = "0.3141,-0.2718,0.1414,0.1732,-0.2236,0.2449";

void move_to_target(int domain, const std::string& identity) {
  RunResult r = jointctl({"enable", "--timeout", "10"}, domain, identity);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  r = jointctl({"move", "--positions", kTargetText, "--speed-scale", "0.5", "--wait", "--timeout",
                "20"},
               domain, identity);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const json::Value done = last_json_line(r.out);
  const json::Value* q = json::find(done, "positions");
  ASSERT_TRUE(q && q->is_array() && (*q).size() == 6) << r.out;
  for (std::size_t j = 0; j < 6; ++j)
    EXPECT_NEAR((*q)[j].get<double>(), kTarget[j], 2e-3) << "joint " << j + 1;
}

TEST(DdsSecurityProcess, OperatorEnablesAndMovesASecuredJointd) {
  const TestPki& pki = TestPki::get();
  ASSERT_EQ(pki.error, "");
  const int domain = unique_domain();
  Subprocess jd;
  start_jointd(jd, domain, pki.a + "/jointd");
  EXPECT_NE(jd.err().find("secured with " + pki.a + "/jointd"), std::string::npos) << jd.err();
  move_to_target(domain, pki.a + "/operator");
  EXPECT_EQ(state_of(domain, pki.a + "/operator"), "active");
  const RunResult l = jointctl({"list"}, domain, pki.a + "/observer");
  ASSERT_EQ(l.exit_code, 0) << l.err;
  EXPECT_NE(l.out.find("\"security\":\"secured\""), std::string::npos) << l.out;
}

TEST(DdsSecurityProcess, ObserverReadsStatusButItsCommandIsRefusedAndNeverExecuted) {
  const TestPki& pki = TestPki::get();
  ASSERT_EQ(pki.error, "");
  const int domain = unique_domain();
  Subprocess jd;
  start_jointd(jd, domain, pki.a + "/jointd");
  EXPECT_EQ(state_of(domain, pki.a + "/observer"), "inactive");
  const RunResult r = jointctl({"enable", "--timeout", "10"}, domain, pki.a + "/observer");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const json::Value v = last_json_line(r.out);
  ASSERT_TRUE(v.contains("error")) << r.out;
  EXPECT_EQ(v.at("error").get<std::string>(), "not permitted to write jointd/command as CN=observer");
  EXPECT_EQ(v.at("code").get<std::string>(), "not_permitted");
  // Never executed: still inactive, and the journal never heard of a command.
  EXPECT_EQ(state_of(domain, pki.a + "/operator"), "inactive");
  kill(jd.pid(), SIGTERM);
  EXPECT_EQ(jd.wait_exit(15), 0) << jd.err();
  EXPECT_NE(jd.err().find("DDS: 0 commands received"), std::string::npos) << jd.err();
}

// The participants (GUID prefixes) whose endpoints on jointd's topics a participant discovers.
struct EndpointCounter : dds::PresenceListener {
  std::mutex mutex;
  std::vector<std::string> owners;
  void seen(const std::string& topic, const eprosima::fastrtps::rtps::GUID_t& guid) {
    if (topic.rfind("jointd/", 0) != 0) return;
    std::ostringstream s;
    s << guid.guidPrefix;
    std::lock_guard<std::mutex> l(mutex);
    owners.push_back(s.str());
  }
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    seen(info.info.topicName().c_str(), info.info.guid());
  }
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    seen(info.info.topicName().c_str(), info.info.guid());
  }
  // Endpoints of the controllers heard of (not of the unsecured jointctl runs also heard).
  int of_controllers() {
    int n = 0;
    std::lock_guard<std::mutex> l(mutex);
    for (const dds::ControllerPresence& c : controllers())
      n += static_cast<int>(std::count(owners.begin(), owners.end(), c.guid.substr(0, c.guid.find('|'))));
    return n;
  }
};

TEST(DdsSecurityProcess, NoCertificateOrAnotherCaSeesNoJointdTopicAndCannotCommand) {
  const TestPki& pki = TestPki::get();
  ASSERT_EQ(pki.error, "");
  const int domain = unique_domain();
  Subprocess jd;
  start_jointd(jd, domain, pki.a + "/jointd");
  // A plain participant, listening the whole time.
  EndpointCounter plain;
  dds::ParticipantOptions po;
  po.domain_id = domain;
  po.name = "plain";
  dds::ParticipantPtr p = dds::create_participant(po, &plain);
  // Without a certificate: nothing answers, and the client says why.
  RunResult r = jointctl({"enable", "--timeout", "3"}, domain);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("runs secured"), std::string::npos) << r.err;
  r = jointctl({"status", "--controller", "puma560", "--timeout", "3"}, domain);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  // A certificate of another CA: rejected, nothing answers either.
  r = jointctl({"enable", "--controller", "puma560", "--timeout", "3"}, domain, pki.b + "/operator");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("no jointd named puma560"), std::string::npos) << r.err;
  // Meanwhile an operator of the right CA went through discovery and matching with jointd
  // (the fact that discovery ran while the others listened): the state is unchanged by them.
  EXPECT_EQ(state_of(domain, pki.a + "/operator"), "inactive");
  // It heard jointd's participant announcement (that is in the clear), nothing more.
  ASSERT_EQ(plain.controllers().size(), 1u);
  EXPECT_TRUE(plain.controllers().front().secured);
  EXPECT_EQ(plain.of_controllers(), 0);
  // And it could have: the unsecured jointctl runs' endpoints it did discover.
  EXPECT_FALSE(plain.owners.empty());
  kill(jd.pid(), SIGTERM);
  EXPECT_EQ(jd.wait_exit(15), 0) << jd.err();
  EXPECT_NE(jd.err().find("DDS: 0 commands received"), std::string::npos) << jd.err();
}

// A copy of a/jointd to spoil.
std::string copy_identity(const std::string& from, const std::string& name) {
  const std::string to = TestPki::get().root + "/" + name;
  fs::remove_all(to);
  fs::copy(from, to);
  return to;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

RunResult start_refused(const std::string& identity, int domain) {
  return run_program({kBin + "jointd", "--dds-domain", std::to_string(domain), "--duration", "5",
                      "--rt-priority", "0", "--security", identity},
                     60);
}

TEST(DdsSecurityProcess, SpoiledFilesRefuseTheStartNamingTheFile) {
  const TestPki& pki = TestPki::get();
  ASSERT_EQ(pki.error, "");
  const int domain = unique_domain();
  // Tampered: one topic of the signed permissions changed after signing.
  std::string d = copy_identity(pki.a + "/jointd", "tampered");
  std::string text = read_file(d + "/permissions.p7s");
  const auto at = text.find("<topic>jointd/command</topic>");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 29, "<topic>jointd/*</topic>      ");
  write_file(d + "/permissions.p7s", text);
  RunResult r = start_refused(d, domain);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(d + "/permissions.p7s"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("real-time thread"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("booted"), std::string::npos) << "the drives were touched:\n" << r.err;
  // Unsigned: the plain XML in place of the signed document.
  d = copy_identity(pki.a + "/jointd", "unsigned");
  fs::copy_file(d + "/governance.xml", d + "/governance.p7s", fs::copy_options::overwrite_existing);
  r = start_refused(d, domain);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(d + "/governance.p7s: the governance is not signed"), std::string::npos)
      << r.err;
  // Missing.
  d = copy_identity(pki.a + "/jointd", "missing");
  fs::remove(d + "/cert.pem");
  r = start_refused(d, domain);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(d + "/cert.pem: No such file or directory"), std::string::npos) << r.err;
  // A key others may read.
  d = copy_identity(pki.a + "/jointd", "open-key");
  fs::permissions(d + "/key.pem", fs::perms::owner_read | fs::perms::owner_write |
                                      fs::perms::group_read | fs::perms::others_read);
  r = start_refused(d, domain);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(d + "/key.pem: the private key is readable or writable by others than its "
                           "owner (mode 0644)"),
            std::string::npos)
      << r.err;
  // A jointd identity signed by another CA than the permissions CA it is given.
  d = copy_identity(pki.a + "/jointd", "foreign-cert");
  fs::copy_file(pki.b + "/jointd/cert.pem", d + "/cert.pem", fs::copy_options::overwrite_existing);
  fs::copy_file(pki.b + "/jointd/key.pem", d + "/key.pem", fs::copy_options::overwrite_existing);
  r = start_refused(d, domain);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(d + "/cert.pem"), std::string::npos) << r.err;
}

TEST(DdsSecurityProcess, CheckConfigSaysWhichModeItWillRunIn) {
  const TestPki& pki = TestPki::get();
  ASSERT_EQ(pki.error, "");
  RunResult r = run_program({kBin + "jointd", "--check-config"}, 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("security: unsecured (the default)"), std::string::npos) << r.out;
  r = run_program({kBin + "jointd", "--check-config", "--security", pki.a + "/jointd"}, 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("security: secured with " + pki.a + "/jointd as CN=jointd"),
            std::string::npos)
      << r.out;
  const std::string d = copy_identity(pki.a + "/jointd", "check-unsigned");
  fs::copy_file(d + "/permissions.xml", d + "/permissions.p7s",
                fs::copy_options::overwrite_existing);
  r = run_program({kBin + "jointd", "--check-config", "--security", d}, 60);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(d + "/permissions.p7s: the permissions document is not signed"),
            std::string::npos)
      << r.err;
  // --security-if-present: a directory that is not there is the unsecured mode, said so.
  r = run_program(
      {kBin + "jointd", "--check-config", "--security-if-present", pki.root + "/nothing-here"}, 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("security: unsecured"), std::string::npos) << r.out;
}

// The bytes of a capture file.
bool contains_double(const std::string& bytes, double v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  return bytes.find(std::string(b, sizeof v)) != std::string::npos;
}

// Captures the domain's UDP traffic on lo while a move to kTarget runs; the pcap's bytes, or
// empty with `skip` set when tshark cannot capture here.
std::string capture_move(const std::string& jointd_identity, const std::string& client_identity,
                         std::string& skip) {
  const int domain = unique_domain();
  const int first_port = 7400 + 250 * domain;
  const std::string file = TestPki::get().root + "/capture-" + std::to_string(domain) + ".pcapng";
  Subprocess capture("/usr/bin/tshark",
                     {"-i", "lo", "-n", "-f",
                      "udp portrange " + std::to_string(first_port) + "-" +
                          std::to_string(first_port + 249),
                      "-w", file});
  if (!capture.wait_for_stderr("Capturing on", std::chrono::seconds(30))) {
    skip = "tshark cannot capture here: " + capture.finish("", std::chrono::seconds(5)).err;
    return "";
  }
  {
    Subprocess jd;
    start_jointd(jd, domain, jointd_identity);
    move_to_target(domain, client_identity);
    kill(jd.pid(), SIGTERM);
    EXPECT_EQ(jd.wait_exit(15), 0) << jd.err();
  }
  capture.send_signal(SIGINT);
  const auto r = capture.finish("", std::chrono::seconds(10));
  if (r.exit_code != 0) {
    skip = "tshark cannot capture here: " + r.err;
    return "";
  }
  return read_file(file);
}

TEST(DdsSecurityProcess, ACaptureOfASecuredMoveHoldsNoneOfItsJointValues) {
  if (access("/usr/bin/tshark", X_OK) != 0) GTEST_SKIP() << "no /usr/bin/tshark";
  const TestPki& pki = TestPki::get();
  ASSERT_EQ(pki.error, "");
  std::string skip;
  // The check can fail: unsecured, the command's values are on the wire.
  const std::string plain = capture_move("", "", skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  ASSERT_GT(plain.size(), 10'000u);
  for (double v : kTarget) EXPECT_TRUE(contains_double(plain, v)) << v << " not in the capture";
  const std::string secured = capture_move(pki.a + "/jointd", pki.a + "/operator", skip);
  if (!skip.empty()) GTEST_SKIP() << skip;
  ASSERT_GT(secured.size(), 10'000u) << "the capture did not see the secured traffic";
  for (double v : kTarget) EXPECT_FALSE(contains_double(secured, v)) << v << " in plain bytes";
  EXPECT_EQ(secured.find("0.3141"), std::string::npos);
}

}  // namespace
}  // namespace jointd::test
