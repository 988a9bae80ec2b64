// The loop's first second against its later ones (docs/benchmarks.md, "The loop's start"):
// wake-up latency of cycles 1-1000 and 1001-2000 of a fresh process shaped like jointd (the
// PUMA 560 booted on the in-process rig, a DDS bridge and its Fast DDS threads on loopback,
// the loop thread at SCHED_FIFO with mlockall), started two ways in alternating runs:
//   before  the thread's setup as jointd did it until 2026-12: make_thread_realtime in the
//           thread, the Pacer's first deadline counted from its construction before the thread
//   after   prepare_loop_thread (daemon/realtime_loop.hpp): setup, stack prefault, warm-up,
//           then the schedule started
// Each run is its own process (mlockall's cost depends on what is mapped); the table gives
// every run and the medians per way.
//   bench_loop_startup [--runs N] [--cycles-per-half N] [--rt-priority N] [--no-dds]
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "daemon/controller.hpp"
#include "daemon/dds/bridge.hpp"
#include "daemon/in_process_rig.hpp"
#include "daemon/realtime_loop.hpp"

extern char** environ;

namespace {

using namespace jointd;
using namespace jointd::daemon;
using namespace jointd::protocol;

struct Settings {
  int runs = 5;
  int half = 1000;  // cycles per half
  int priority = 80;
  bool dds = true;
};

// One run (in this process): prints the latencies (ns) of 2 * half cycles on one line.
int child(const std::string& way, const Settings& s) {
  const ControllerConfig config = load_controller_config("puma560");
  InProcessRig rig(config.file);
  Controller controller(config, rig.controller_buses());
  controller.start_boot(rig.now_ns());
  while (!controller.boot_step(rig.now_ns())) rig.step(0.001);
  if (!controller.boot_ok()) return 1;
  std::unique_ptr<jointd::dds::DdsBridge> bridge;
  if (s.dds) {
    jointd::dds::BridgeOptions bo;
    bo.participant.domain_id = 150 + static_cast<int>(getpid() % 80);
    bridge = std::make_unique<jointd::dds::DdsBridge>(controller, bo);
    bridge->start();
  }
  RealtimeOptions ro;
  ro.priority = s.priority;
  const std::size_t n = static_cast<std::size_t>(2 * s.half);
  std::vector<std::int64_t> latency(n);  // made (and touched) before the loop
  auto pacer = std::make_unique<Pacer>(static_cast<std::int64_t>(config.period * 1e9));
  std::string notes;
  std::thread rt([&] {
    if (way == "before")
      notes = make_thread_realtime(ro).notes;
    else
      notes = prepare_loop_thread(ro, *pacer).notes;
    for (std::size_t k = 0; k < n; ++k) {
      const CycleTiming t = pacer->wait();
      controller.cycle(rig.now_ns(), t);
      rig.step(config.period);
      pacer->done();
      latency[k] = t.latency_ns;
    }
  });
  rt.join();
  if (bridge) bridge->stop();
  if (!notes.empty())
    std::fprintf(stderr, "bench_loop_startup: running without: %s\n", notes.c_str());
  for (std::int64_t l : latency) std::printf("%lld ", static_cast<long long>(l));
  std::printf("\n");
  return 0;
}

struct Half {
  double p99_us = 0, max_us = 0;
  int late = 0;       // wake-ups more than one period late
  long worst_at = 0;  // the cycle (1-based in its half) of the latest wake-up
};

Half summarize(std::vector<std::int64_t> v, std::int64_t period_ns) {
  Half h;
  h.worst_at = std::max_element(v.begin(), v.end()) - v.begin() + 1;
  h.late = static_cast<int>(
      std::count_if(v.begin(), v.end(), [&](std::int64_t l) { return l > period_ns; }));
  std::sort(v.begin(), v.end());
  const std::size_t i99 = static_cast<std::size_t>(0.99 * static_cast<double>(v.size() - 1) + 0.5);
  h.p99_us = static_cast<double>(v[i99]) / 1e3;
  h.max_us = static_cast<double>(v.back()) / 1e3;
  return h;
}

// Runs this program as a child for one run; returns its latencies.
std::vector<std::int64_t> run_child(const char* self, const std::string& way, const Settings& s) {
  int out[2];
  if (pipe(out) != 0) return {};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_addclose(&fa, out[0]);
  std::vector<std::string> args{self,
                                "--child",
                                way,
                                "--cycles-per-half",
                                std::to_string(s.half),
                                "--rt-priority",
                                std::to_string(s.priority)};
  if (!s.dds) args.push_back("--no-dds");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(out[1]);
  std::string text;
  char buf[65536];
  ssize_t got;
  while (rc == 0 && (got = read(out[0], buf, sizeof buf)) > 0)
    text.append(buf, static_cast<std::size_t>(got));
  close(out[0]);
  int status = 0;
  if (rc == 0) waitpid(pid, &status, 0);
  std::vector<std::int64_t> v;
  char* p = text.data();
  char* end = nullptr;
  for (long long x = std::strtoll(p, &end, 10); end != p; x = std::strtoll(p, &end, 10)) {
    v.push_back(x);
    p = end;
  }
  return v;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  std::string child_way;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--runs" && has_value)
      s.runs = std::atoi(argv[++i]);
    else if (a == "--cycles-per-half" && has_value)
      s.half = std::atoi(argv[++i]);
    else if (a == "--rt-priority" && has_value)
      s.priority = std::atoi(argv[++i]);
    else if (a == "--no-dds")
      s.dds = false;
    else if (a == "--child" && has_value)
      child_way = argv[++i];
    else {
      std::fprintf(
          stderr,
          "bench_loop_startup: unknown argument '%s'\nusage: bench_loop_startup [--runs N] "
          "[--cycles-per-half N] [--rt-priority N] [--no-dds]\n",
          a.c_str());
      return 2;
    }
  }
  if (s.runs < 1 || s.half < 10 || s.priority < 0 || s.priority > 99) {
    std::fprintf(stderr,
                 "bench_loop_startup: --runs >= 1, --cycles-per-half >= 10, --rt-priority 0..99\n");
    return 2;
  }
  if (!child_way.empty()) return child(child_way, s);

  const std::int64_t period_ns =
      static_cast<std::int64_t>(load_controller_config("puma560").period * 1e9);
  std::printf(
      "PUMA 560, in-process rig, %s, SCHED_FIFO %d, period %.1f ms; %d runs per way, "
      "alternating; wake-up latency in us\n",
      s.dds ? "DDS bridge" : "no DDS", s.priority, static_cast<double>(period_ns) / 1e6, s.runs);
  std::printf("%-7s %4s | %-34s | %-34s\n", "way", "run", "cycles 1..N: p99 / max (at) / late",
              "cycles N+1..2N: p99 / max (at) / late");
  struct Acc {
    std::vector<double> p99a, maxa, p99b, maxb, latea, lateb;
  } acc[2];
  const char* ways[2] = {"before", "after"};
  for (int r = 0; r < s.runs; ++r) {
    for (int w = 0; w < 2; ++w) {
      const std::vector<std::int64_t> l = run_child(argv[0], ways[w], s);
      if (l.size() != static_cast<std::size_t>(2 * s.half)) {
        std::fprintf(stderr, "bench_loop_startup: run %d (%s) failed\n", r + 1, ways[w]);
        return 1;
      }
      const Half a = summarize({l.begin(), l.begin() + s.half}, period_ns);
      const Half b = summarize({l.begin() + s.half, l.end()}, period_ns);
      std::printf("%-7s %4d | %7.0f / %7.0f (%4ld) / %3d | %7.0f / %7.0f (%4ld) / %3d\n", ways[w],
                  r + 1, a.p99_us, a.max_us, a.worst_at, a.late, b.p99_us, b.max_us, b.worst_at,
                  b.late);
      std::fflush(stdout);
      acc[w].p99a.push_back(a.p99_us);
      acc[w].maxa.push_back(a.max_us);
      acc[w].latea.push_back(a.late);
      acc[w].p99b.push_back(b.p99_us);
      acc[w].maxb.push_back(b.max_us);
      acc[w].lateb.push_back(b.late);
    }
  }
  std::printf("\nmedian over %d runs (N = %d)\n", s.runs, s.half);
  std::printf("%-7s | %-10s %-10s %-6s | %-10s %-10s %-6s\n", "way", "first p99", "first max",
              "late", "next p99", "next max", "late");
  for (int w = 0; w < 2; ++w)
    std::printf("%-7s | %10.0f %10.0f %6.0f | %10.0f %10.0f %6.0f\n", ways[w], median(acc[w].p99a),
                median(acc[w].maxa), median(acc[w].latea), median(acc[w].p99b), median(acc[w].maxb),
                median(acc[w].lateb));
  return 0;
}
