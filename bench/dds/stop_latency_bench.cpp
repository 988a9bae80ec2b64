// An operator's one-shot stop as it is typed (docs/dds.md, "jointctl: the client"): N runs of
// `jointctl stop` against one jointd on its in-process rig (PUMA 560, --rt-priority 0), each a
// fresh process, timed from just before the fork to
//   ack   the ack's JSON line on jointctl's stdout (what the operator waits for)
//   exit  the process gone (what a script waits for: the ack plus Fast DDS's teardown)
// named (--controller puma560) and unnamed (no --controller) in alternating runs, so both see
// the same load; the arm enabled first, so each stop is accepted. Prints every run's figures on stderr with --verbose, the table on stdout.
//   bench_stop [--runs N] [--jointd PATH] [--jointctl PATH] [--verbose]
// PATHs default to this build's programs; give another build's to compare (before/after).
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/support/subprocess.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Settings {
  int runs = 30;
  std::string jointd = std::string(JOINTD_BIN_DIR) + "/jointd";
  std::string jointctl = std::string(JOINTD_BIN_DIR) + "/jointctl";
  bool verbose = false;
};

struct Run {
  double ack_ms = -1;   // -1: no ack line
  double exit_ms = -1;  // -1: did not exit in time
  int exit_code = -1;
};

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

Run one_stop(const Settings& s, int domain, bool named) {
  std::vector<std::string> args{"stop", "--dds-domain", std::to_string(domain), "--timeout", "5"};
  if (named) args.insert(args.end(), {"--controller", "puma560"});
  Run r;
  const Clock::time_point t0 = Clock::now();
  jointd::test::Subprocess p(s.jointctl, args);
  for (;;) {
    const std::optional<std::string> line = p.read_line(std::chrono::seconds(10));
    if (!line) break;
    if (line->find("\"accepted\"") != std::string::npos) {
      r.ack_ms = ms_since(t0);
      break;
    }
  }
  const jointd::test::Subprocess::Result done = p.finish("", std::chrono::seconds(10));
  if (done.exit_code >= 0) r.exit_ms = ms_since(t0);
  r.exit_code = done.exit_code;
  if (r.ack_ms < 0) std::fprintf(stderr, "bench_stop: no ack; stderr: %s\n", done.err.c_str());
  return r;
}

struct Figures {
  double p50 = 0, p99 = 0, max = 0;
  int missing = 0;
};

Figures figures(std::vector<double> v) {
  Figures f;
  f.missing = static_cast<int>(std::count(v.begin(), v.end(), -1.0));
  v.erase(std::remove(v.begin(), v.end(), -1.0), v.end());
  if (v.empty()) return f;
  std::sort(v.begin(), v.end());
  // The ceil(q n)-th smallest: p99 of up to 100 runs is their largest.
  const auto rank = [&](double q) {
    const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size()) + 0.999999);
    return v[std::min(v.size(), std::max<std::size_t>(k, 1)) - 1];
  };
  f.p50 = rank(0.5);
  f.p99 = rank(0.99);
  f.max = v.back();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) {
      s.runs = std::atoi(argv[++i]);
    } else if (a == "--jointd" && i + 1 < argc) {
      s.jointd = argv[++i];
    } else if (a == "--jointctl" && i + 1 < argc) {
      s.jointctl = argv[++i];
    } else if (a == "--verbose") {
      s.verbose = true;
    } else {
      std::fprintf(stderr,
                   "usage: bench_stop [--runs N] [--jointd PATH] [--jointctl PATH] [--verbose]\n"
                   "bench_stop: unknown argument %s\n",
                   a.c_str());
      return 2;
    }
  }
  if (s.runs < 1) {
    std::fprintf(stderr, "bench_stop: --runs must be at least 1\n");
    return 2;
  }
  // 100..149: the tests use 10..99, bench_dds 1..9, bench_loop_startup 150..229.
  const int domain = 100 + static_cast<int>(getpid() % 50);
  jointd::test::Subprocess daemon;
  if (!daemon.start({s.jointd, "--in-process-rig", "--dds-domain", std::to_string(domain),
                     "--rt-priority", "0"}, jointd::test::Stdout::kInherit) ||
      !daemon.wait_for_stderr("real-time thread", 60)) {
    std::fprintf(stderr, "bench_stop: %s did not start: %s\n", s.jointd.c_str(),
                 daemon.err().c_str());
    return 1;
  }
  // An enabled arm, so that each stop is accepted (an inactive one refuses it: wrong_state).
  {
    jointd::test::Subprocess enable(s.jointctl, {"enable", "--dds-domain", std::to_string(domain),
                                                 "--controller", "puma560", "--timeout", "10"});
    if (enable.finish("", std::chrono::seconds(20)).exit_code != 0)
      std::fprintf(stderr, "bench_stop: the arm could not be enabled; the stops will be refused\n");
  }
  std::vector<double> ack[2], exit[2];
  int refused = 0;
  for (int i = 0; i < 2 * s.runs; ++i) {
    const bool named = i % 2 == 0;
    const Run r = one_stop(s, domain, named);
    daemon.drain_stderr();  // its journal lines: the pipe must never fill
    ack[named].push_back(r.ack_ms);
    exit[named].push_back(r.exit_ms);
    if (r.exit_code != 0) ++refused;
    if (s.verbose)
      std::fprintf(stderr, "%-8s ack %8.1f ms  exit %8.1f ms  status %d\n",
                   named ? "named" : "unnamed", r.ack_ms, r.exit_ms, r.exit_code);
  }
  kill(daemon.pid(), SIGTERM);
  daemon.wait_exit(30);

  std::printf("jointctl stop against jointd --in-process-rig (PUMA 560), DDS domain %d, %d runs "
              "each, ms from fork\n",
              domain, s.runs);
  std::printf("%-28s %9s %9s %9s %8s\n", "", "p50", "p99", "max", "missing");
  for (const bool named : {true, false}) {
    for (const bool to_exit : {false, true}) {
      const Figures f = figures(to_exit ? exit[named] : ack[named]);
      const std::string what = std::string(named ? "--controller puma560" : "unnamed") +
                               (to_exit ? ", exit" : ", ack");
      std::printf("%-28s %9.1f %9.1f %9.1f %8d\n", what.c_str(), f.p50, f.p99, f.max, f.missing);
    }
  }
  if (refused > 0) std::printf("(%d runs exited with a status other than 0)\n", refused);
  return 0;
}
