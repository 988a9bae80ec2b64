// jointd's DDS edge across two processes, as jointctl meets jointd: a stand-in daemon
// (tests/daemon/dds dds_bridge_helper: DdsBridge on a fake controller writing a snapshot every
// 2 ms, no rate cap) in a child process, the client here.
//   BM_CommandRoundTrip: jointd/command written -> its jointd/command_ack taken (enable; the fake
//                        loop acks inside submit(), so this is DDS + bridge wake-up, twice)
//   BM_StatusLatency:    snapshot written into the port (CLOCK_MONOTONIC stamp) -> jointd/status
//                        sample taken here; includes the bridge's poll period (1 ms)
// Run: bench_dds --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (JOINTD_BENCH_DDS_POLL_US=N: the bridge's poll period in µs instead of 1000)
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <vector>

#include "daemon/dds/convert.hpp"
#include "tests/tools/subprocess.hpp"
#include "tools/dds_client.hpp"

namespace {

namespace daemon = jointd::daemon;
namespace tools = jointd::tools;
namespace test = jointd::test;
namespace dds = jointd::dds;

struct Remote {
  int domain = 1 + static_cast<int>(getpid() % 9);  // 1..9: the tests use 10..99
  std::unique_ptr<test::Subprocess> helper;
  std::unique_ptr<tools::DdsClient> client;
  Remote() {
    std::vector<std::string> args{std::to_string(domain), "--no-rate-cap"};
    if (const char* poll = std::getenv("JOINTD_BENCH_DDS_POLL_US")) {
      args.push_back("--poll-us");
      args.push_back(poll);
    }
    helper = std::make_unique<test::Subprocess>(DDS_BRIDGE_HELPER_PATH, args);
    if (helper->read_line(std::chrono::seconds(10)) != std::optional<std::string>("ready"))
      throw std::runtime_error("dds_bridge_helper did not start");
    dds::ParticipantOptions o;
    o.domain_id = domain;
    client = std::make_unique<tools::DdsClient>(o);
    if (!client->wait_ready_for_commands(tools::Clock::now() + std::chrono::seconds(10)))
      throw std::runtime_error("no answer from dds_bridge_helper");
  }
};

Remote& remote() {
  static Remote r;
  return r;
}

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void BM_CommandRoundTrip(benchmark::State& state) {
  Remote& r = remote();
  daemon::Command c;
  c.kind = daemon::CommandKind::kEnable;
  std::uint64_t lost = 0;
  for (auto _ : state) {
    c.id = tools::fresh_command_id();
    r.client->send(dds::to_msg(c));
    if (!r.client->wait_ack(c.id, tools::Clock::now() + std::chrono::seconds(2))) ++lost;
  }
  state.counters["lost"] = static_cast<double>(lost);
}
BENCHMARK(BM_CommandRoundTrip)->Unit(benchmark::kMicrosecond)->Iterations(300);

void BM_StatusLatency(benchmark::State& state) {
  Remote& r = remote();
  jointd_msgs::Status s;
  // Drop what queued up before timing starts.
  while (r.client->next_status(s, tools::Clock::now())) {
  }
  std::vector<double> us;
  us.reserve(1000);
  for (auto _ : state) {
    if (!r.client->next_status(s, tools::Clock::now() + std::chrono::seconds(2))) {
      state.SkipWithError("no status within 2 s");
      break;
    }
    const double t = static_cast<double>(monotonic_ns() - s.stamp_ns()) * 1e-9;
    state.SetIterationTime(t);
    us.push_back(t * 1e6);
  }
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  state.counters["p50_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[us.size() * 99 / 100];
  state.counters["max_us"] = us.back();
}
BENCHMARK(BM_StatusLatency)->Unit(benchmark::kMicrosecond)->UseManualTime()->Iterations(1000);

}  // namespace

BENCHMARK_MAIN();
