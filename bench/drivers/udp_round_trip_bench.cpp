// The cannelloni UDP transport's cycle round trip on 127.0.0.1: the master side sends one cycle
// (6 RPDOs + SYNC in one datagram), a rig thread answers with 6 TPDOs in one datagram, and the
// time until the master has all 6 is one sample. Arg 0: both sides busy-poll their non-blocking
// sockets (a dedicated core each, as a pinned real-time loop would have); arg 1: both sides sleep
// in poll() until the datagram arrives (what a shared machine can afford). Reports p50 / p99 /
// max over all iterations.
#include <benchmark/benchmark.h>

#include <poll.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "drivers/can/udp_bus.hpp"
#include "drivers/util/clock.hpp"

namespace {

using namespace jointd::can;

std::int64_t mono_ns() { return jointd::util::monotonic_now_ns(); }

void wait_readable(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  ::poll(&p, 1, timeout_ms);
}

void BM_UdpCycleRoundTrip(benchmark::State& state) {
  const bool sleep_in_poll = state.range(0) == 1;
  std::string e;
  // Kernel-chosen ports (no collisions with tests running meanwhile): bind the master side on
  // port 0 to learn a port, open the rig towards it, then reopen the master towards the rig.
  UdpBusOptions m, r;
  m.local_port = 0;
  m.remote_port = 9;  // replaced below once the rig's port is known
  auto probe = UdpBus::open(m, &e);
  if (!probe) {
    state.SkipWithError(e.c_str());
    return;
  }
  r.local_port = 0;
  r.remote_port = probe->local_port();
  auto rig = UdpBus::open(r, &e);
  if (!rig) {
    state.SkipWithError(e.c_str());
    return;
  }
  const std::uint16_t master_port = probe->local_port();
  probe.reset();
  m.local_port = master_port;
  m.remote_port = rig->local_port();
  auto master = UdpBus::open(m, &e);
  if (!master || !rig) {
    state.SkipWithError(e.c_str());
    return;
  }
  std::atomic<bool> stop{false};
  std::thread rig_thread([&] {
    CanFrame f;
    int rpdos = 0;
    while (!stop.load(std::memory_order_relaxed)) {
      if (rig->receive(f, 0) != BusResult::kOk) {
        if (sleep_in_poll) wait_readable(rig->wait_fd(), 10);
        continue;
      }
      if ((f.id & 0x780) == 0x200) ++rpdos;
      if (f.id == 0x080) {  // SYNC: answer with the TPDOs
        for (std::uint32_t n = 1; n <= 6; ++n) {
          CanFrame t = make_frame(0x180 + n, {});
          t.len = 8;
          t.data[0] = static_cast<std::uint8_t>(rpdos);
          rig->send(t);
        }
        rig->flush();
        rpdos = 0;
      }
    }
  });
  std::vector<double> samples;
  samples.reserve(1 << 20);
  CanFrame f;
  for (auto _ : state) {
    const std::int64_t t0 = mono_ns();
    for (std::uint32_t n = 1; n <= 6; ++n) {
      CanFrame p = make_frame(0x200 + n, {});
      p.len = 6;
      master->send(p);
    }
    master->send(make_frame(0x080, {}));
    master->flush();
    int got = 0;
    const std::int64_t give_up = t0 + 100'000'000;
    while (got < 6 && mono_ns() < give_up) {
      const BusResult got_one = master->receive(f, 0);
      if (got_one == BusResult::kOk && (f.id & 0x780) == 0x180)
        ++got;
      else if (got_one == BusResult::kWouldBlock && sleep_in_poll)
        wait_readable(master->wait_fd(), 100);
    }
    const double dt = static_cast<double>(mono_ns() - t0) * 1e-9;
    state.SetIterationTime(dt);
    samples.push_back(dt);
    if (got < 6) {
      state.SkipWithError("rig did not answer within 100 ms");
      break;
    }
  }
  stop = true;
  rig_thread.join();
  if (samples.empty()) return;
  std::sort(samples.begin(), samples.end());
  auto pct = [&](double p) {
    return samples[std::min(samples.size() - 1,
                            static_cast<std::size_t>(p * static_cast<double>(samples.size())))];
  };
  state.counters["p50_us"] = pct(0.50) * 1e6;
  state.counters["p99_us"] = pct(0.99) * 1e6;
  state.counters["max_us"] = samples.back() * 1e6;
  state.counters["datagrams_per_cycle"] = 2;
}
BENCHMARK(BM_UdpCycleRoundTrip)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("sleep_in_poll")
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);

}  // namespace
