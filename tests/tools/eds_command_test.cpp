// jointctl canopen eds, the program: each EDS of the corpus imports into an entry; the PUMA 560
// written with those entries is served by jointsim from the same EDS files and jointd boots
// every node (the six servos to operational with their PDO maps, the CiA 408 valve at the
// CiA 301 layer). Bad EDS files and arguments exit 2 naming file:line or the argument.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "config/canopen_loader.hpp"
#include "tests/drivers/support/free_port.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/tools/imported_arm.hpp"

namespace jointd {
namespace {

const std::string kJointctl = JOINTCTL_PATH;

TEST(CanopenEdsProgram, EachCorpusFileImportsIntoAnEntryTheLoaderReads) {
  for (const char* eds : {"acme-ax402.eds", "nordhaven-nds2.eds", "pv408-valve.eds"}) {
    const test::RunResult r = test::run_program(
        {kJointctl, "canopen", "eds", test::corpus(eds), "--name", "j1", "--node", "7"});
    ASSERT_EQ(r.exit_code, 0) << eds << r.err;
    EXPECT_NE(r.out.find("- name: j1\n  node: 7\n"), std::string::npos) << r.out;
    std::string section =
        "canopen:\n  cycle_rate: 250\n  buses:\n    - name: can0\n"
        "      uri: loopback://x\n      drives:\n";
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) section += "        " + line + "\n";
    const config::CanopenConfig c = config::load_canopen_string(section, eds);
    EXPECT_EQ(c.buses[0].nodes[0].id, 7);
  }
}

TEST(CanopenEdsProgram, BadFilesAndArgumentsExit2WithWhere) {
  const std::string bad =
      std::string(JOINTD_BINARY_DIR) + "/bad-" + std::to_string(getpid()) + ".eds";
  std::ofstream(bad) << "[DeviceInfo]\nVendorNumber=0x1\n[MandatoryObjects]\nSupportedObjects=1\n"
                        "1=0x1000\n[1000]\nParameterName=Device type\nDataType=0x0007\n"
                        "AccessType=ro\nDefaultValue=0x1g\n";
  test::RunResult r = test::run_program({kJointctl, "canopen", "eds", bad});
  std::remove(bad.c_str());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad + ":10:14: [1000] DefaultValue: expected an integer"), std::string::npos)
      << r.err;
  r = test::run_program({kJointctl, "canopen", "eds", "/nonexistent.eds"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent.eds"), std::string::npos) << r.err;
  r = test::run_program(
      {kJointctl, "canopen", "eds", test::corpus("acme-ax402.eds"), "--node", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--node '0' must be a node id 1..127"), std::string::npos) << r.err;
  r = test::run_program(
      {kJointctl, "canopen", "eds", test::corpus("pv408-valve.eds"), "--mdoe", "csp"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--mode"), std::string::npos) << "did you mean: " << r.err;
}

TEST(CanopenEdsProgram, JointsimServesTheImportedArmAndJointdBootsIt) {
  const std::uint16_t jd_port = test::free_udp_port(), sim_port = test::free_udp_port();
  const std::string jd_uri =
      "udp://127.0.0.1:" + std::to_string(sim_port) + "?local=" + std::to_string(jd_port);
  const std::string sim_uri =
      "udp://127.0.0.1:" + std::to_string(jd_port) + "?local=" + std::to_string(sim_port);
  const test::ImportedArm arm = test::imported_arm(kJointctl, jd_uri);
  for (const std::string& e : arm.entries) ASSERT_FALSE(e.empty());
  const std::string file =
      std::string(JOINTD_BINARY_DIR) + "/eds-arm-" + std::to_string(getpid()) + ".yaml";
  std::ofstream(file) << arm.text;
  test::Subprocess sim;
  ASSERT_TRUE(sim.start(
      {std::string(JOINTD_BINARY_DIR) + "/bin/jointsim", "--config", file, "--bus", sim_uri}, jointd::test::Stdout::kInherit));
  ASSERT_TRUE(sim.wait_for_stderr("jointsim: ready", 20)) << sim.err();
  EXPECT_NE(sim.err().find("serving nodes 1,2,3,4,5,6,10"), std::string::npos) << sim.err();
  const test::RunResult jd =
      test::run_program({std::string(JOINTD_BINARY_DIR) + "/bin/jointd", "--config", file,
                         "--no-dds", "--duration", "1", "--rt-priority", "0"},
                        60);
  std::remove(file.c_str());
  EXPECT_EQ(jd.exit_code, 0) << jd.err;
  for (int n = 1; n <= 6; ++n)
    EXPECT_NE(jd.err.find("node " + std::to_string(n) + " (j" + std::to_string(n) +
                          "): operational after"),
              std::string::npos)
        << jd.err;
  EXPECT_NE(jd.err.find("node 10 (valve1): operational after"), std::string::npos) << jd.err;
  EXPECT_NE(jd.err.find("device type 0x00010198"), std::string::npos) << jd.err;
  EXPECT_NE(jd.err.find("booted 6 drives"), std::string::npos) << jd.err;
  EXPECT_NE(jd.err.find("booting -> inactive"), std::string::npos) << jd.err;
  EXPECT_EQ(jd.err.find("fault"), std::string::npos) << jd.err;
}

}  // namespace
}  // namespace jointd
