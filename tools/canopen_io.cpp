#include "tools/canopen_io.hpp"

#include <poll.h>

#include <chrono>
#include <thread>

#include "cli/args.hpp"
#include "cli/interrupt.hpp"
#include "drivers/util/clock.hpp"

namespace jointd::tools {

std::int64_t steady_ns() { return util::monotonic_now_ns(); }

std::uint8_t parse_node(const std::string& s) {
  std::size_t used = 0;
  long v = -1;
  try {
    v = std::stol(s, &used, 0);
  } catch (...) {
  }
  if (used != s.size() || v < 1 || v > 127)
    throw cli::UsageError("node '" + s + "' must be a number 1..127");
  return static_cast<std::uint8_t>(v);
}

std::vector<std::uint8_t> parse_nodes(const std::string& s) {
  std::vector<std::uint8_t> out;
  std::size_t pos = 0;
  while (pos <= s.size()) {
    const std::size_t comma = s.find(',', pos);
    const std::string item =
        s.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const std::size_t dash = item.find('-');
    if (dash != std::string::npos && dash > 0) {
      const std::uint8_t a = parse_node(item.substr(0, dash)),
                         b = parse_node(item.substr(dash + 1));
      if (b < a) throw cli::UsageError("node range '" + item + "' runs backwards");
      for (unsigned n = a; n <= b; ++n) out.push_back(static_cast<std::uint8_t>(n));
    } else {
      out.push_back(parse_node(item));
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

void wait_for_traffic(can::Bus& bus) {
  const int fd = bus.wait_fd();
  if (fd >= 0) {
    pollfd p{fd, POLLIN, 0};
    ::poll(&p, 1, 1);
  } else {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void run_transfer(can::Bus& bus, canopen::SdoClient& c, const std::function<void()>& wait) {
  while (!c.finished() && !cli::InterruptScope::requested()) {
    const std::int64_t now = steady_ns();
    can::CanFrame f;
    while (bus.receive(f, now) == can::BusResult::kOk) c.on_frame(f, now);
    while (c.poll(now, &f)) bus.send(f);
    bus.flush();
    if (!c.finished()) wait();
  }
  can::CanFrame f;
  while (c.poll(steady_ns(), &f)) bus.send(f);  // a final abort
  bus.flush();
}

}  // namespace jointd::tools
