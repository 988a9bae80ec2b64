// rig/examples/waist_example_main: the program writes one panels CSV per figure (tools/plot_record.py's
// layout: "# TITLE", time, PANEL|UNIT|LABEL columns) and prints the table of docs/rig.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_command.hpp"

namespace jointd::rig {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
  return cells;
}

TEST(WaistExampleProgram, WritesAPanelsCsvPerFigureAndTheTable) {
  const fs::path dir = fs::path(::testing::TempDir()) / "waist_example_test";
  fs::remove_all(dir);
  int status = -1;
  const std::string out = test::run_command(
      std::string(WAIST_EXAMPLE_PATH) + " " + dir.string() + " 2>&1", &status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("| trapezoid (book) | 12.56 | 45.94 |"), std::string::npos) << out;
  EXPECT_NE(out.find("| trapezoid, 2 x K_H |"), std::string::npos) << out;
  const struct {
    const char* file;
    std::size_t columns;  // besides time
    const char* panel;
  } figures[] = {{"waist_trapezoid.csv", 5, "motor angle|rad|θ_m"},
                 {"waist_jerk_limited.csv", 5, "tool deflection δ|mm|δ"},
                 {"waist_delta_trapezoid_vs_jerk_limited.csv", 4, "vibration part of δ|mm|jerk-limited"},
                 {"waist_sensitivity.csv", 6, "tool deflection δ|mm|2 × K_P"}};
  for (const auto& f : figures) {
    std::ifstream in(dir / f.file);
    ASSERT_TRUE(in) << f.file;
    std::string title, header, row, last;
    std::getline(in, title);
    std::getline(in, header);
    EXPECT_EQ(title.rfind("# Waist", 0), 0u) << f.file << ": " << title;
    const std::vector<std::string> names = split(header);
    ASSERT_EQ(names.size(), f.columns + 1) << header;
    EXPECT_EQ(names[0], "time");
    EXPECT_NE(header.find(f.panel), std::string::npos) << header;
    std::size_t rows = 0;
    while (std::getline(in, row)) {
      EXPECT_EQ(split(row).size(), names.size()) << f.file << " row " << rows;
      last = row;
      ++rows;
    }
    EXPECT_GT(rows, 4000u) << f.file;  // 5 s every 1 ms
    EXPECT_NEAR(std::stod(split(last)[0]), 5.0, 1e-3) << f.file;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace jointd::rig
