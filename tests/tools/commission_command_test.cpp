// jointctl commission, the program, against jointsim serving the imported arm from the EDS
// corpus: the file that describes the drives gives no difference (exit 0); a file with a wrong
// ratio, a node that is not on the bus and without the valve that is, lists each difference
// (exit 1) with YAML that matches the drives — and nothing on the rig changes state (SDO reads).
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <regex>

#include "config/canopen_loader.hpp"
#include "tests/drivers/support/free_port.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/tools/imported_arm.hpp"

namespace jointd {
namespace {

const std::string kJointctl = JOINTCTL_PATH;

class Commission : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::uint16_t jd_port = test::free_udp_port(), sim_port = test::free_udp_port();
    uri_ = "udp://127.0.0.1:" + std::to_string(sim_port) + "?local=" + std::to_string(jd_port);
    const std::string sim_uri =
        "udp://127.0.0.1:" + std::to_string(jd_port) + "?local=" + std::to_string(sim_port);
    arm_ = test::imported_arm(kJointctl, uri_);
    file_ = write("match", arm_.text);
    ASSERT_TRUE(sim_.start({std::string(JOINTD_BINARY_DIR) + "/bin/jointsim", "--config", file_,
                            "--bus", sim_uri, "--drive-states"}, jointd::test::Stdout::kInherit));
    ASSERT_TRUE(sim_.wait_for_stderr("jointsim: ready", 20)) << sim_.err();
    ASSERT_TRUE(sim_.wait_for_stderr("node 6 not ready to switch on -> switch on disabled", 20))
        << sim_.err();
  }
  void TearDown() override {
    for (const std::string& f : files_) std::remove(f.c_str());
  }
  std::string write(const std::string& tag, const std::string& text) {
    const std::string f = std::string(JOINTD_BINARY_DIR) + "/commission-" + tag + "-" +
                          std::to_string(getpid()) + ".yaml";
    std::ofstream(f) << text;
    files_.push_back(f);
    return f;
  }
  test::RunResult commission(const std::string& file, const std::string& extra = "") {
    std::vector<std::string> args{kJointctl, "commission", "--robot", file};
    if (!extra.empty()) args.push_back(extra);
    return test::run_program(args, 60);
  }
  std::string uri_, file_;
  std::vector<std::string> files_;
  test::ImportedArm arm_;
  test::Subprocess sim_;
};

TEST_F(Commission, AFileThatMatchesHasNoDifference) {
  const std::size_t journal = sim_.err().size();
  const test::RunResult r = commission(file_);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("7 of 127 nodes answered"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no differences: the drives match"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("counts_per_rev                  1048576 (0x6092/0x6091)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("DIFFERS"), std::string::npos) << r.out;
  // Reads only: no drive changed state on the rig meanwhile.
  sim_.drain_stderr();
  EXPECT_EQ(sim_.err().find(" -> ", journal), std::string::npos) << sim_.err().substr(journal);
}

TEST_F(Commission, AWrongRatioAMissingNodeAndAnUnlistedOneAreListed) {
  std::string text = arm_.text;
  // j2's counts_per_rev wrong, a j7 on node 11 nobody answers for, the valve left out.
  const std::size_t canopen = text.find("\ncanopen:\n");
  const std::size_t at = text.find("counts_per_rev: 131072", text.find("- name: j2\n", canopen));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 22, "counts_per_rev: 4096");
  const std::size_t valve =
      text.find("        # canopen: buses: - drives: entry\n", text.find("- name: j6\n", canopen));
  ASSERT_NE(valve, std::string::npos);
  text.replace(valve, text.size() - valve,  // the valve's entry ends the file
               "        - name: j7\n          node: 11\n          scaling: {counts_per_rev: 4096, "
               "rated_torque: 1}\n");
  const test::RunResult r = commission(write("wrong", text), "--json");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("node 2 (j2): scaling.counts_per_rev: the drive says 131072 (0x608F), the "
                       "file 4096"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("node 11 (j7): in the file, but it did not answer on can0"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("node 10: on the bus (device type 0x00010198, \\\"PV-408 servo valve\\\"), "
                       "not in the file"),
            std::string::npos)
      << r.out;
  // Three differences, no more (j1, j3..j6 match).
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  const std::size_t list = r.out.find("\"differences\":[");
  ASSERT_NE(list, std::string::npos);
  const std::string diffs = r.out.substr(list, r.out.find(']', list) - list);
  std::size_t separators = 0;
  for (std::size_t i = diffs.find("\",\""); i != std::string::npos; i = diffs.find("\",\"", i + 1))
    ++separators;
  EXPECT_EQ(separators, 2u) << diffs;
  // The suggested YAML loads, with j2's ratio as the drive has it and the valve's entry.
  const std::size_t y = r.out.find("\"suggested_yaml\":\"");
  ASSERT_NE(y, std::string::npos);
  std::string yaml = r.out.substr(y + 18, r.out.find("\"}", y) - y - 18);
  yaml = std::regex_replace(yaml, std::regex(R"(\\n)"), "\n");
  yaml = std::regex_replace(yaml, std::regex(R"(\\")"), "\"");
  const config::CanopenConfig c = config::load_canopen_string(
      "canopen:\n  cycle_rate: 250\n  buses:\n    - name: can0\n      uri: " + uri_ +
          "\n      drives:\n" + yaml,
      "suggested.yaml");
  ASSERT_EQ(c.buses[0].nodes.size(), 2u) << yaml;
  EXPECT_EQ(c.buses[0].nodes[0].name, "j2");
  EXPECT_NEAR(c.drives[0][0].scaling.counts_per_rad * 2 * M_PI, 131072.0, 1e-6);
  EXPECT_EQ(c.buses[0].nodes[1].id, 10);
  EXPECT_EQ(c.buses[0].nodes[1].expected_device_type, 0x00010198u);
  EXPECT_EQ(c.buses[0].nodes[1].expected_vendor, 0x00000B0Fu);
}

TEST_F(Commission, UsageAndConfigErrorsExit2) {
  test::RunResult r = commission(file_, "--timeout=0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--timeout"), std::string::npos) << r.err;
  r = commission(write("broken", "canopen:\n  cycle_rate: -1\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cycle_rate"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace jointd
