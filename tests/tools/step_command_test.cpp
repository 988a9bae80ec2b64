// tools/step_command: `jointctl step` against jointd on its in-process rig, end to end over DDS
// (the kStep command, the recorder, the analysis, the model): the rig's DC axis — puma560_1khz's
// j1 closed by jointd's PD through a cst drive — answers with the overshoot and period
// (4-24)/(4-25) predict, within 5 %; a Pgain doubled by `param set` changes the next step as
// the model says; the text table and --json; the record file; refusals with
// their sentence (exit 1) and usage errors (exit 2). Every wait is for a fact.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/daemon/dds/fake_port.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/loop_priority.hpp"
#include "tools/json.hpp"

namespace jointd::test {
namespace {

namespace fs = std::filesystem;

json::Value parse(const std::string& line) {
  auto v = json::parse(line, nullptr);
  return v ? *v : json::Value();
}

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("jointd_step_" + std::to_string(getpid()) + "_" + name))
      .string();
}

// The same DC axis as tests/daemon/controller_step_test.cpp: ω0 ≈ 7 rad/s, ξ ≈ 0.25.
std::string dc_axis_file() {
  std::ifstream in(std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560_1khz.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string j1 = "        - name: j1\n          node: 1\n          mode: csp\n";
  text.replace(text.find(j1), j1.size(),
               "        - name: j1\n          node: 1\n          mode: cst\n");
  const std::string map = "map: [controlword, target_position]";
  text.replace(text.find(map), map.size(), "map: [controlword, target_torque]");
  text += "controller:\n  pid:\n    j1: {Pgain: 0.0495, Dgain: 0.00204}\n";
  const std::string path = temp_path("dc_axis.yaml");
  std::ofstream(path) << text;
  return path;
}

struct Daemon {
  int domain = unique_domain();
  std::string file = dc_axis_file();
  Subprocess jointd;
  Daemon() {
    EXPECT_TRUE(jointd.start({std::string(JOINTD_PATH), "--config", file, "--in-process-rig",
                              "--dds-domain", std::to_string(domain), "--rt-priority",
                              kLoopPriority, "--duration", "300"}, jointd::test::Stdout::kInherit));
    EXPECT_TRUE(jointd.wait_for_stderr("real-time thread", 30)) << jointd.err();
  }
  ~Daemon() {
    if (jointd.pid() > 0) {
      kill(jointd.pid(), SIGTERM);
      jointd.wait_exit(20);
    }
    fs::remove(file);
  }
  Subprocess::Result jointctl(std::vector<std::string> words, int seconds = 60) const {
    words.insert(words.end(), {"--dds-domain", std::to_string(domain), "--timeout", "10"});
    return run_program(JOINTCTL_PATH, words, "", std::chrono::seconds(seconds));
  }
};

TEST(StepCommand, TheDcAxisMatchesTheModelWithinFivePercent) {
  Daemon d;
  // Not enabled: refused with the controller's sentence.
  auto r = d.jointctl({"step", "--joint", "1", "--amplitude", "0.02", "--robot", d.file});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("step is not possible in state inactive"), std::string::npos) << r.out;
  ASSERT_EQ(d.jointctl({"enable"}).exit_code, 0);
  // The at-rest check waits for the enable's settling on its own: retried until accepted.
  const std::string csv = temp_path("step.csv");
  json::Value j;
  for (int attempt = 0; attempt < 10; ++attempt) {
    r = d.jointctl({"step", "--joint", "1", "--amplitude", "0.02", "--duration", "5", "--robot",
                    d.file, "--json", "--output", csv});
    if (r.exit_code == 0 || r.out.find("still moves") == std::string::npos) break;
  }
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  j = parse(r.out);
  json::Value m = j["measured"];
  json::Value p = j["model"]["predicted"];
  ASSERT_TRUE(m.contains("period") && m["period"].is_number()) << r.out;
  ASSERT_TRUE(p.is_object()) << r.out;
  std::printf("jointctl step: measured overshoot %.4f period %.4f s omega0 %.3f xi %.4f; model "
              "overshoot %.4f period %.4f s omega0 %.3f xi %.4f; %g samples, %g missing\n",
              m["overshoot"].get<double>(), m["period"].get<double>(), m["omega0"].get<double>(),
              m["xi"].get<double>(), p["overshoot"].get<double>(), p["period"].get<double>(),
              j["model"]["omega0"].get<double>(), j["model"]["xi"].get<double>(),
              j["samples"].get<double>(), j["missing_cycles"].get<double>());
  EXPECT_EQ(j["model"]["loop"].get<std::string>(), "PD torque");
  EXPECT_EQ(j["model"]["gains_from"].get<std::string>(), "controller.pid.j1");
  EXPECT_NEAR(m["overshoot"].get<double>(), p["overshoot"].get<double>(),
              0.05 * p["overshoot"].get<double>());
  EXPECT_NEAR(m["period"].get<double>(), p["period"].get<double>(), 0.05 * p["period"].get<double>());
  EXPECT_EQ(j["samples"].get<double>(), 5000);  // every cycle of the 5 s window at 1 kHz
  EXPECT_EQ(j["missing_cycles"].get<double>(), 0);
  EXPECT_TRUE(m["settled"].get<bool>());
  // The record: the samples before the step and the step's, one row each.
  {
    std::ifstream f(csv);
    std::string line;
    int rows = -1;  // the header
    while (std::getline(f, line)) ++rows;
    EXPECT_GE(rows, 5000) << csv;
  }
  fs::remove(csv);
  EXPECT_EQ(j["model"]["gains"].get<std::string>(), "jointd/params");  // as the file: nothing set yet

  // A gain changed live changes the next step as the model says: Pgain doubled, ω0 (4-24) grows
  // by √2 and ξ (4-25) shrinks by √2 (more overshoot, a shorter period); the model is of the
  // running gains (jointd/params), not the file's.
  const double omega0_before = m["omega0"].get<double>(), xi_before = m["xi"].get<double>();
  r = d.jointctl({"param", "set", "controller.pid.j1.Pgain", "0.099"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (int attempt = 0; attempt < 10; ++attempt) {
    r = d.jointctl({"step", "--joint", "1", "--amplitude", "-0.02", "--duration", "5", "--robot",
                    d.file, "--json"});
    if (r.exit_code == 0 || r.out.find("still moves") == std::string::npos) break;
  }
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  j = parse(r.out);
  m = j["measured"];
  p = j["model"]["predicted"];
  ASSERT_TRUE(m.contains("period") && m["period"].is_number() && p.is_object()) << r.out;
  std::printf("after param set Pgain 0.0495 -> 0.099: measured omega0 %.3f (x%.4f) xi %.4f "
              "(x%.4f); model omega0 %.3f xi %.4f\n",
              m["omega0"].get<double>(), m["omega0"].get<double>() / omega0_before,
              m["xi"].get<double>(), m["xi"].get<double>() / xi_before,
              j["model"]["omega0"].get<double>(), j["model"]["xi"].get<double>());
  EXPECT_EQ(j["model"]["gains"].get<std::string>(), "jointd/params");
  EXPECT_NEAR(m["omega0"].get<double>() / omega0_before, std::sqrt(2.0), 0.05 * std::sqrt(2.0));
  EXPECT_NEAR(m["xi"].get<double>() / xi_before, 1 / std::sqrt(2.0), 0.05 / std::sqrt(2.0));
  EXPECT_NEAR(m["overshoot"].get<double>(), p["overshoot"].get<double>(),
              0.05 * p["overshoot"].get<double>());
  EXPECT_NEAR(m["period"].get<double>(), p["period"].get<double>(), 0.05 * p["period"].get<double>());
  EXPECT_NEAR(j["model"]["omega0"].get<double>(), omega0_before * std::sqrt(2.0),
              0.05 * omega0_before * std::sqrt(2.0));

  // The table for people: the same figures, measured beside the model — here without --robot:
  // the model is the file jointd runs (jointd/params names it), not the shipped robot of its
  // name (puma560_1khz, whose j1 the drive closes).
  r = d.jointctl({"step", "--joint", "j1", "--amplitude", "0.02", "--duration", "4"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* row : {"step joint 1 (j1), position 0.02 rad", "measured",
                          "model (PD torque, controller.pid.j1 from jointd/params)",
                          "rise time 10-90 %", "overshoot", "settling time 2 %",
                          "steady-state error", "period", "omega0", "xi"})
    EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;

  // Too large: the bound and the limit named; nothing moved (the setpoint is as before).
  r = d.jointctl({"step", "--joint", "2", "--amplitude", "0.06"});
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("joint 2 (j2): step 0.06 above 0.05, half the following-error limit at "
                       "rest 0.1"),
            std::string::npos)
      << r.out;
}

TEST(StepCommand, UsageErrorsExit2NamingTheOption) {
  Daemon d;
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"step", "--amplitude", "0.01"}, "--joint"},
      {{"step", "--joint", "1"}, "--amplitude"},
      {{"step", "--joint", "1", "--amplitude", "0.01", "--mode", "torque"},
       "--mode: expected position or velocity, found 'torque'"},
      {{"step", "--joint", "1", "--amplitude", "0.01", "--duration", "20"}, "--duration"},
      {{"step", "--joint", "7", "--amplitude", "0.01"}, "--joint: expected a joint number 1..6"},
      {{"step", "--joint", "1", "--amplitude", "0.01", "--output", "x.txt"}, "--output x.txt"},
  };
  for (const auto& [words, says] : cases) {
    const auto r = d.jointctl(words);
    EXPECT_EQ(r.exit_code, 2) << words[1] << ": " << r.out << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << says << "\n" << r.err;
  }
}

}  // namespace
}  // namespace jointd::test
