// libFuzzer: run_jsonl over arbitrary input, with a handler using the input helpers the commands
// use. Every non-blank line must give exactly one output line, each a JSON object, and the exit
// status must say whether any line was an error.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "tools/jsonl.hpp"

namespace json = jointd::json;
namespace tools = jointd::tools;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::istringstream in(input);
  std::ostringstream out;
  const int rc = tools::run_jsonl(in, out, [](const json::Value& line) {
    tools::check_keys(line, {"q", "pose", "t", "name", "flag"});
    json::Value r = json::Value::object();
    r["q"] = tools::to_json(tools::get_vector(line, "q", 0));
    if (auto t = tools::get_optional_number(line, "t")) r["t"] = *t;
    if (auto n = tools::get_optional_string(line, "name")) r["name"] = *n;
    if (auto f = tools::get_optional_bool(line, "flag")) r["flag"] = *f;
    if (line.contains("pose"))
      r["pose"] = tools::to_json(tools::get_matrix(line, "pose", 2, 2));
    return r;
  });
  // Count the non-blank input lines the way run_jsonl splits them.
  std::size_t expected_lines = 0;
  {
    std::istringstream again(input);
    for (std::string l; std::getline(again, l);) {
      if (l.find_first_not_of(" \t\r") != std::string::npos) ++expected_lines;
    }
  }
  std::istringstream result(out.str());
  std::size_t lines = 0;
  bool any_error = false;
  for (std::string l; std::getline(result, l);) {
    ++lines;
    const std::optional<json::Value> v = json::parse(l);
    if (!v || !v->is_object()) __builtin_trap();
    if (v->contains("error")) any_error = true;
  }
  if (lines != expected_lines) __builtin_trap();
  if (rc != (any_error ? 1 : 0)) __builtin_trap();
  return 0;
}
