// Runs a shell command for a test (tshark, tools it may lack): its stdout (and stderr, if the
// command redirects it) and its wait status.
#pragma once

#include <cstdio>
#include <string>

namespace jointd::test {

inline std::string run_command(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  *status = pclose(p);
  return out;
}

}  // namespace jointd::test
