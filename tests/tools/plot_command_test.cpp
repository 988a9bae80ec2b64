// tools/plot_command + plot_record.py's panels layout (the rig's examples): `jointctl plot` draws
// a "# TITLE" / time / PANEL|UNIT|LABEL CSV with the title, one titled panel per PANEL, UNIT on
// its y axis and a legend entry per column; a malformed header is refused naming the column.
// (The record layout is tested with a real recording in record_command_test.cpp.)
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/subprocess.hpp"

namespace jointd::test {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return (fs::path(::testing::TempDir()) / ("jointd_plot_command_test_" + name)).string();
}

std::string read_file(const std::string& path) {
  std::string bytes;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    char buf[65536];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes.append(buf, n);
    std::fclose(f);
  }
  return bytes;
}

TEST(PlotPanels, TitlesUnitsAndLegendsComeFromTheCsv) {
  const std::string csv = temp_path("panels.csv");
  {
    std::ofstream f(csv);
    f << "# Waist, a test of the panels layout\n"
         "time,motor angle|rad|θ_m,tool deflection|mm|trapezoid,tool deflection|mm|jerk-limited\n";
    for (int k = 0; k <= 100; ++k)
      f << k * 0.01 << "," << k * 0.02 << "," << (k % 10) * 0.1 << "," << (k % 5) * 0.1 << "\n";
  }
  for (const char* ext : {".svg", ".png"}) {
    const std::string out = temp_path(std::string("panels") + ext);
    const auto p = run_program(JOINTCTL_PATH, {"plot", csv, "--output", out}, "",
                               std::chrono::seconds(120));
    if (p.exit_code == 2 && p.err.find("matplotlib") != std::string::npos)
      GTEST_SKIP() << "python3-matplotlib not installed (scripts/test.sh installs it)";
    ASSERT_EQ(p.exit_code, 0) << p.err;
    EXPECT_EQ(p.out, "{\"output\":\"" + out + "\"}\n");
    const std::string bytes = read_file(out);
    if (std::string(ext) == ".png") {
      EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    } else {
      for (const char* text : {"Waist, a test of the panels layout", "motor angle", "rad",
                               "tool deflection", "mm", "trapezoid", "jerk-limited", "time (s)"})
        EXPECT_NE(bytes.find(text), std::string::npos) << text;
    }
    fs::remove(out);
  }
  fs::remove(csv);
}

TEST(PlotPanels, AMalformedHeaderIsRefusedNamingTheColumn) {
  const std::string csv = temp_path("bad.csv");
  std::ofstream(csv) << "time,angle|rad\n0,1\n0.1,2\n";
  auto p = run_program(JOINTCTL_PATH, {"plot", csv}, "", std::chrono::seconds(120));
  if (p.exit_code == 2 && p.err.find("matplotlib") != std::string::npos &&
      p.err.find("column") == std::string::npos)
    GTEST_SKIP() << "python3-matplotlib not installed (scripts/test.sh installs it)";
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("column 'angle|rad': expected PANEL|UNIT|LABEL"), std::string::npos) << p.err;
  std::ofstream(csv) << "time,a|rad|x,a|mm|y\n0,1,2\n";
  p = run_program(JOINTCTL_PATH, {"plot", csv}, "", std::chrono::seconds(120));
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("panel 'a' is in rad, not mm"), std::string::npos) << p.err;
  std::ofstream(csv) << "time,a|rad|x\n0,1\n";
  p = run_program(JOINTCTL_PATH, {"plot", csv, "--joints", "j1"}, "", std::chrono::seconds(120));
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("is a panels CSV"), std::string::npos) << p.err;
  fs::remove(csv);
}

// A record CSV cut short (a recording killed mid-write), or a cell that is not a number: refused
// with the file's line and the column, exit 2 — not a Python traceback.
TEST(PlotRecord, ABadRowIsRefusedNamingItsLineAndColumn) {
  const std::string csv = temp_path("rows.csv");
  const std::string header = "time,cycle,j1.position,j1.setpoint_position\n";
  struct Case {
    std::string body, sentence;
  };
  const Case cases[] = {
      {"0,1,0.1,0.1\n0.004,2,0.1",
       ":3: no value for column 'j1.setpoint_position' (fewer values "
       "than the header has columns: a truncated file?)"},
      {"0,1,0.1,0.1\n0.004,2,abc,0.1\n",
       ":3: column 'j1.position': expected a number, found 'abc'"},
      {"0,1,0.1,0.1,7\n", ":2: more values than the header has columns"},
  };
  for (const Case& c : cases) {
    std::ofstream(csv) << header << c.body;
    const auto p = run_program(JOINTCTL_PATH, {"plot", csv}, "", std::chrono::seconds(120));
    if (p.exit_code == 2 && p.err.find("matplotlib") != std::string::npos)
      GTEST_SKIP() << "python3-matplotlib not installed (scripts/test.sh installs it)";
    EXPECT_EQ(p.exit_code, 2) << p.err;
    EXPECT_NE(p.err.find(csv + c.sentence), std::string::npos) << p.err;
    EXPECT_EQ(p.err.find("Traceback"), std::string::npos) << p.err;
  }
  fs::remove(csv);
}

}  // namespace
}  // namespace jointd::test
