// libFuzzer: the controller's sections of a robot file (`controller:`, `safety:`, and whatever
// else the input appends) after the shipped PUMA 560's text. Whatever the text, loading either
// succeeds with a usable configuration (every motor bound to a drive, finite positive limits) or
// throws config::ConfigError naming the problems — never another exception, never a crash.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "config/diagnostics.hpp"
#include "controller_config/controller_config.hpp"

namespace {
std::string base_text() {
  std::ifstream in(JOINTD_SOURCE_DIR "/config/robots/puma560.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string base = base_text();
  static const std::string path =
      "/tmp/jointd-controller-fuzz-" + std::to_string(getpid()) + ".yaml";
  {
    std::ofstream out(path, std::ios::trunc);
    out << base << '\n';
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const jointd::daemon::ControllerConfig c = jointd::daemon::load_controller_config(path);
    if (c.drives.size() != static_cast<std::size_t>(c.robot.nq)) std::abort();
    for (int j = 0; j < c.robot.nq; ++j) {
      const double e = c.supervisor.following_error[static_cast<std::size_t>(j)];
      if (!(std::isfinite(e) && e > 0)) std::abort();
    }
    if (!(c.period > 0) || !(c.enable_timeout > 0) || !(c.feedforward >= 0 && c.feedforward <= 1))
      std::abort();
  } catch (const jointd::config::ConfigError&) {
  }
  return 0;
}
