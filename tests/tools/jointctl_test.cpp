// End to end: the built jointctl binary (and the JSON Lines echo test program) over pipes:
// stdout lines, stderr messages and exit codes (interfaces.md: 0 ok, 1 some line failed,
// 2 usage/config error).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/support/subprocess.hpp"
#include "tools/json.hpp"

namespace jointd {
namespace {

using test::run_program;
using test::Subprocess;
using namespace std::chrono_literals;

const std::string kJointctl = JOINTCTL_PATH;
const std::string kEcho = JSONL_ECHO_PATH;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// Names in the "commands:" block of `jointctl --help`.
std::vector<std::string> listed_commands() {
  std::vector<std::string> names;
  bool in_list = false;
  for (const std::string& l : lines_of(run_program(kJointctl, {"--help"}).out)) {
    if (l == "commands:") {
      in_list = true;
    } else if (in_list && l.size() > 2) {
      names.push_back(l.substr(2, l.find(' ', 2) - 2));
    }
  }
  return names;
}

TEST(Jointctl, VersionPrintsTheProjectVersion) {
  const auto r = run_program(kJointctl, {"version"}, "ignored input\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("jointd ") + JOINTD_VERSION + "\n");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(run_program(kJointctl, {"--version"}).out, r.out);
}

TEST(Jointctl, HelpListsEveryCommandAndEachCommandHasHelp) {
  const auto r = run_program(kJointctl, {"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(contains(r.out, "usage: jointctl <command> [options]")) << r.out;
  // Every listed command answers --help with its usage, exit 0.
  const std::vector<std::string> names = listed_commands();
  for (const std::string& name : names) {
    const auto h = run_program(kJointctl, {name, "--help"});
    EXPECT_EQ(h.exit_code, 0) << name;
    EXPECT_TRUE(contains(h.out, "usage: jointctl " + name)) << name << ": " << h.out;
    EXPECT_EQ(run_program(kJointctl, {"help", name}).out, h.out) << name;
  }
  EXPECT_GE(names.size(), 1u);
  EXPECT_EQ(run_program(kJointctl, {"help", "nosuch"}).exit_code, 2);
  EXPECT_TRUE(contains(r.out, "  version  ")) << r.out;
}

TEST(Jointctl, NoCommandIsAUsageError) {
  const auto r = run_program(kJointctl, {});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(contains(r.err, "usage: jointctl")) << r.err;
}

TEST(Jointctl, UnknownCommandExits2WithTheListAndAHint) {
  auto r = run_program(kJointctl, {"frobnicate", "--robot", "x"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(contains(r.err, "unknown command 'frobnicate'")) << r.err;
  EXPECT_TRUE(contains(r.err, "  version  ")) << r.err;
  r = run_program(kJointctl, {"verison"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "(did you mean 'version'?)")) << r.err;
}

TEST(Jointctl, UnknownOptionsAndStrayArgumentsExit2) {
  auto r = run_program(kJointctl, {"version", "--bogus"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(contains(r.err, "jointctl version: unknown option '--bogus'")) << r.err;
  r = run_program(kJointctl, {"version", "stray"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "unexpected argument 'stray'")) << r.err;
}

TEST(Jointctl, UnreadableRobotFileIsAConfigErrorForEveryRobotCommand) {
  // interfaces.md: exit 2 for usage/config errors, nothing read, nothing written to stdout.
  int checked = 0;
  for (const std::string& name : listed_commands()) {
    if (!contains(run_program(kJointctl, {name, "--help"}).out, "--robot")) continue;
    const std::string file = "/nonexistent/jointd-test-robot.yaml";
    const auto r = run_program(kJointctl, {name, "--robot", file}, "{\"q\":[0,0,0,0,0,0]}\n");
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_EQ(r.out, "") << name;
    EXPECT_TRUE(contains(r.err, "jointctl " + name + ": ")) << name << ": " << r.err;
    EXPECT_TRUE(contains(r.err, file)) << name << ": " << r.err;
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "no command takes --robot yet";
}

// ---------------------------------------------------------------------------------------------
// The JSON Lines protocol over a real pipe (run_jsonl in a separate process).

TEST(JsonlPipe, BatchWritesOneLinePerInputLineAndExitStatus) {
  const auto r = run_program(kEcho, {},
                             "{\"q\":[1,2,3]}\n"
                             "\n"
                             "{\"q\":[1,\"2\"]}\n"
                             "not json\n"
                             "{\"q\":[0.1,0.2]}\n");
  EXPECT_EQ(r.exit_code, 1);
  const std::vector<std::string> out = lines_of(r.out);
  ASSERT_EQ(out.size(), 4u) << r.out;
  EXPECT_EQ(out[0], R"({"sum":6,"n":3})");
  EXPECT_EQ(out[1],
            R"({"error":"line 3: key 'q' element [1]: expected a number, found a string \"2\""})");
  EXPECT_EQ(out[2],
            R"({"error":"line 4: invalid JSON at column 1: expected a JSON value, found 'not'"})");
  EXPECT_EQ(out[3], R"({"sum":0.30000000000000004,"n":2})");
  for (const std::string& l : out) EXPECT_TRUE(json::parse(l).has_value()) << l;
  EXPECT_EQ(r.err, "");
}

TEST(JsonlPipe, AllGoodExitsZero) {
  const auto r = run_program(kEcho, {}, "{\"q\":[]}\n{\"q\":[-1]}\n");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(lines_of(r.out),
            (std::vector<std::string>{R"({"sum":0,"n":0})", R"({"sum":-1,"n":1})"}));
}

TEST(JsonlPipe, AnswersEachLineBeforeTheNextIsSent) {
  // A script driving the tool interactively: the reply must arrive while stdin stays open.
  Subprocess p(kEcho, {});
  for (int i = 1; i <= 5; ++i) {
    ASSERT_TRUE(p.write_stdin("{\"q\":[" + std::to_string(i) + ",1]}\n"));
    const std::optional<std::string> line = p.read_line(10s);
    ASSERT_TRUE(line.has_value()) << "no reply to line " << i << " while stdin is open";
    EXPECT_EQ(*line, "{\"sum\":" + std::to_string(i + 1) + ",\"n\":2}");
  }
  ASSERT_TRUE(p.write_stdin("{\"q_sed\":[]}\n"));
  const std::optional<std::string> line = p.read_line(10s);
  ASSERT_TRUE(line.has_value());
  EXPECT_EQ(*line, R"({"error":"line 6: unknown key 'q_sed'; known keys: q"})");
  const auto r = p.finish("", 10s);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace jointd
