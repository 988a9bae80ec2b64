// Serves a test slave set on the cannelloni UDP transport in real time (steady clock, 0.2 ms
// poll), for tests that put the slaves in another process and for manual commissioning trials
// (program test_slave_server).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tests/drivers/support/test_slave.hpp"

namespace jointd::test {

struct UdpSlaveServerOptions {
  std::uint16_t local_port = 15001;
  std::uint16_t remote_port = 15000;
  std::vector<TestSlaveOptions> slaves;
  double duration_s = 20;  // then return
  int ready_fd = -1;        // written to once the socket is bound (test::ReadyPipe)
};

// Returns 0 after duration_s, 3 if the socket could not be opened (message on stderr).
int run_udp_slave_server(const UdpSlaveServerOptions& options);

}  // namespace jointd::test
