// jointctl plot: a record CSV drawn by matplotlib (Debian's python3-matplotlib) into a PNG or SVG:
// per joint setpoint vs actual, following error, effort, on one time axis; or a panels CSV (the
// rig's examples) one panel per column group (tools/plot_record.py).
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <vector>

#include "tools/commands.hpp"
#include "tools/plot_script.hpp"

extern char** environ;

namespace jointd::tools {

namespace {

bool ends_with(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && std::string_view(s).substr(s.size() - tail.size()) == tail;
}

// JOINTD_PYTHON, else Debian's own python3 (where python3-matplotlib lives, whatever else is
// first on PATH), else python3 from PATH.
std::string python() {
  if (const char* p = std::getenv("JOINTD_PYTHON"); p != nullptr && *p != '\0') return p;
  if (access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

}  // namespace

int run_plot(cli::Args& args, std::istream&, std::ostream& out, std::ostream& err) {
  const std::optional<std::string> input = args.positional(0);
  if (!input) throw cli::UsageError("expected the record file: jointctl plot FILE.csv [--output OUT.png|OUT.svg]");
  if (!ends_with(*input, ".csv"))
    throw cli::UsageError(*input + ": jointctl plot reads a record CSV (jointctl record --output FILE.csv)");
  std::string output = args.option("--output").value_or(input->substr(0, input->size() - 4) + ".png");
  if (!ends_with(output, ".png") && !ends_with(output, ".svg"))
    throw cli::UsageError("--output " + output + ": the format comes from the extension, .png or .svg");
  const std::string joints = args.option("--joints").value_or("");
  args.finish();

  const std::string py = python();
  std::vector<std::string> words{py, "-c", kPlotScript, *input, output};
  if (!joints.empty()) words.push_back(joints);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int e = posix_spawnp(&pid, py.c_str(), nullptr, nullptr, argv.data(), environ); e != 0) {
    err << "jointctl plot: cannot run " << py << ": " << std::strerror(e)
        << " (install python3 and python3-matplotlib)\n";
    return 2;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  if (code == 3) {
    err << "jointctl plot: " << py << " has no matplotlib (apt-get install python3-matplotlib)\n";
    return 2;
  }
  if (code != 0) return code == 2 ? 2 : 1;  // the script said what (stderr)
  out << "{\"output\":\"" << output << "\"}\n";
  return 0;
}

}  // namespace jointd::tools
