#include "tests/drivers/support/udp_slave_server.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include <unistd.h>

#include "drivers/can/udp_bus.hpp"

namespace jointd::test {

int run_udp_slave_server(const UdpSlaveServerOptions& options) {
  auto now = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  std::string e;
  can::UdpBusOptions o;
  o.local_port = options.local_port;
  o.remote_port = options.remote_port;
  auto bus = can::UdpBus::open(o, &e);
  if (!bus) {
    std::fprintf(stderr, "test slave server: %s\n", e.c_str());
    return 3;
  }
  if (options.ready_fd >= 0) {
    const char c = 'r';
    (void)!write(options.ready_fd, &c, 1);
  }
  TestSlaveSet set(*bus);
  for (const TestSlaveOptions& s : options.slaves) set.add(s);
  const std::int64_t end = now() + static_cast<std::int64_t>(options.duration_s * 1e9);
  while (now() < end) {
    set.pump(now());
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return 0;
}

}  // namespace jointd::test
