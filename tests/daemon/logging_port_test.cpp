// daemon/logging_port: the command journal writes every outcome, folds a flood into counts per
// kind once a window has its lines, and the lines plus the folded counts are every outcome.
#include "daemon/logging_port.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <string>

namespace jointd::daemon {

using namespace protocol;

namespace {

// A FILE* into memory, read back as a string.
struct MemoryLog {
  char* data = nullptr;
  std::size_t size = 0;
  std::FILE* file = open_memstream(&data, &size);
  ~MemoryLog() {
    if (file) std::fclose(file);
    std::free(data);
  }
  std::string text() {
    std::fflush(file);
    return std::string(data, size);
  }
};

CommandAck ack(std::uint64_t id, AckCode code) {
  CommandAck a;
  a.id = id;
  a.code = code;
  return a;
}

// Lines written for commands plus the counts of the "... and N more" lines.
std::uint64_t outcomes_in(const std::string& text, std::uint64_t* folded_lines = nullptr) {
  std::istringstream in(text);
  std::string line;
  std::uint64_t n = 0, folded = 0;
  const std::regex more(R"(^jointd: \.\.\. and (\d+) more )");
  std::smatch m;
  while (std::getline(in, line)) {
    if (line.rfind("jointd: command ", 0) == 0) ++n;
    if (std::regex_search(line, m, more)) {
      n += std::stoull(m[1]);
      ++folded;
    }
  }
  if (folded_lines) *folded_lines = folded;
  return n;
}

constexpr std::int64_t kMs = 1'000'000;

TEST(CommandJournal, WritesEachOutcomeWithItsReason) {
  MemoryLog log;
  CommandJournal j(log.file);
  j.record(ack(17, AckCode::kAccepted), "accepted", 0);
  j.record(ack(18, AckCode::kWrongState), "move_joints is not possible in state inactive", 0);
  EXPECT_EQ(log.text(),
            "jointd: command 17 accepted\n"
            "jointd: command 18 refused (wrong_state): move_joints is not possible in state "
            "inactive\n");
  EXPECT_EQ(j.outcomes(), 2u);
}

TEST(CommandJournal, FoldsAFloodPerKindAndSaysHowManyWhenTheWindowIsOver) {
  MemoryLog log;
  CommandJournal j(log.file, {.lines_per_window = 5, .window_ns = 1000 * kMs});
  for (std::uint64_t i = 0; i < 40; ++i) j.record(ack(100 + i, AckCode::kBusy), "full", 0);
  for (std::uint64_t i = 0; i < 7; ++i) j.record(ack(200 + i, AckCode::kAccepted), "ok", 10 * kMs);
  j.flush(999 * kMs);  // the window is not over: nothing folded is said yet
  EXPECT_EQ(log.text().find("more"), std::string::npos) << log.text();
  j.flush(1000 * kMs);  // the busy window is over, the accepted one (from 10 ms) not yet
  EXPECT_NE(log.text().find("jointd: ... and 35 more refusals of kind busy\n"), std::string::npos)
      << log.text();
  EXPECT_EQ(log.text().find("more commands accepted"), std::string::npos) << log.text();
  // A new window: lines again.
  j.record(ack(300, AckCode::kBusy), "full", 1500 * kMs);
  EXPECT_NE(log.text().find("jointd: command 300 refused (busy): full\n"), std::string::npos);
  j.flush_all();
  EXPECT_NE(log.text().find("jointd: ... and 2 more commands accepted\n"), std::string::npos)
      << log.text();
  std::uint64_t folded_lines = 0;
  EXPECT_EQ(outcomes_in(log.text(), &folded_lines), 48u) << log.text();
  EXPECT_EQ(folded_lines, 2u);
  EXPECT_EQ(j.outcomes(), 48u);
}

TEST(CommandJournal, AnExpiredWindowIsSummedUpByTheNextOutcomeOfItsKind) {
  MemoryLog log;
  CommandJournal j(log.file, {.lines_per_window = 1, .window_ns = 100 * kMs});
  j.record(ack(1, AckCode::kBusy), "full", 0);
  j.record(ack(2, AckCode::kBusy), "full", 50 * kMs);
  j.record(ack(3, AckCode::kBusy), "full", 150 * kMs);
  EXPECT_EQ(log.text(),
            "jointd: command 1 refused (busy): full\n"
            "jointd: ... and 1 more refusals of kind busy\n"
            "jointd: command 3 refused (busy): full\n");
}

}  // namespace
}  // namespace jointd::daemon
