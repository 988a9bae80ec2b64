// Runs a jointctl subcommand in process on a string of JSON Lines and parses what it wrote.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tools/commands.hpp"
#include "tools/json.hpp"

namespace jointd::test {

struct CommandOutput {
  int code = 0;
  std::vector<json::Value> lines;  // every stdout line, parsed (a line that is not JSON fails)
  std::string raw;
  std::string err;
};

// `words`: what follows the subcommand's name on the command line.
inline CommandOutput run_command(tools::CommandFn fn, std::vector<std::string> words,
                                 const std::string& input) {
  cli::Args args(std::move(words));
  std::istringstream in(input);
  std::ostringstream out, err;
  CommandOutput r;
  r.code = fn(args, in, out, err);
  r.raw = out.str();
  r.err = err.str();
  std::istringstream lines(r.raw);
  for (std::string l; std::getline(lines, l);) {
    std::optional<json::Value> v = json::parse(l, nullptr);
    EXPECT_TRUE(v.has_value()) << l;
    if (v) r.lines.push_back(*v);
  }
  return r;
}

inline std::vector<double> numbers(const json::Value& v) {
  std::vector<double> out;
  for (const json::Value& x : v) out.push_back(x.get<double>());
  return out;
}

}  // namespace jointd::test
