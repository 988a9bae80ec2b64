#include "drivers/can/udp_bus.hpp"

#include <arpa/inet.h>
#include <sys/socket.h>
#include <unistd.h>

#include <poll.h>
#include <time.h>

#include <cerrno>
#include <cstring>

#include "drivers/util/clock.hpp"

namespace jointd::can {

namespace {

constexpr std::size_t kTapMessageSize = 6;

void tap_message(std::uint8_t* b, std::uint8_t what) {
  b[0] = cannelloni::kVersion;
  b[1] = tap::kOpTap;
  b[2] = 'T';
  b[3] = 'A';
  b[4] = 'P';
  b[5] = what;
}

// The command / answer byte of a tap message, or 0 if `b` is not one.
std::uint8_t tap_what(const std::uint8_t* b, std::size_t n) {
  if (n != kTapMessageSize || b[0] != cannelloni::kVersion || b[1] != tap::kOpTap ||
      b[2] != 'T' || b[3] != 'A' || b[4] != 'P')
    return 0;
  return b[5];
}

}  // namespace

bool is_loopback_host(const std::string& host, in_addr* out) {
  in_addr a{};
  const std::string h = host == "localhost" ? "127.0.0.1" : host;
  if (inet_pton(AF_INET, h.c_str(), &a) != 1) return false;
  if ((ntohl(a.s_addr) >> 24) != 127) return false;
  if (out) *out = a;
  return true;
}

std::unique_ptr<UdpBus> UdpBus::open(const UdpBusOptions& options, std::string* error,
                                     UdpOpenError* code) {
  UdpOpenError why = UdpOpenError::kBadAddress;
  auto fail = [&](const std::string& what) -> std::unique_ptr<UdpBus> {
    if (error) *error = what;
    if (code) *code = why;
    return nullptr;
  };
  in_addr remote_addr{};
  if (!is_loopback_host(options.remote_host, &remote_addr))
    return fail("udp bus: remote host '" + options.remote_host +
                "' is not a 127.0.0.0/8 address (only loopback is allowed)");
  if (options.remote_port == 0) return fail("udp bus: remote port missing or 0");

  std::unique_ptr<UdpBus> bus(new UdpBus());
  bus->options_ = options;
  bus->fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  why = UdpOpenError::kSocketError;
  if (bus->fd_ < 0) return fail(std::string("udp bus: socket: ") + std::strerror(errno));
  int big = 1 << 20;
  ::setsockopt(bus->fd_, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  local.sin_port = htons(options.tap ? 0 : options.local_port);
  if (::bind(bus->fd_, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
    const int e = errno;
    if (e == EADDRINUSE) why = UdpOpenError::kAddressInUse;
    return fail("udp bus: bind 127.0.0.1:" + std::to_string(options.local_port) + ": " +
                std::strerror(e) +
                (e == EADDRINUSE ? " (another process holds this end of the bus; "
                                   "add &tap=1 to listen to it read-only)"
                                 : ""));
  }
  socklen_t len = sizeof local;
  ::getsockname(bus->fd_, reinterpret_cast<sockaddr*>(&local), &len);
  bus->bound_port_ = ntohs(local.sin_port);
  bus->name_ = "udp://" + options.remote_host + ":" + std::to_string(options.remote_port) +
               "?local=" + std::to_string(options.tap ? options.local_port : bus->bound_port_);
  bus->remote_.sin_family = AF_INET;
  if (!options.tap) {
    bus->remote_.sin_addr = remote_addr;
    bus->remote_.sin_port = htons(options.remote_port);
    return bus;
  }
  // A tap talks only to the holder of local_port on 127.0.0.1: connected, so datagrams from
  // anyone else are not delivered and a port nobody holds is reported (ECONNREFUSED).
  bus->name_ += "&tap=1";
  const std::string holder = "127.0.0.1:" + std::to_string(options.local_port);
  if (options.local_port == 0) return fail("udp bus: a tap needs the holder's ?local=PORT");
  bus->remote_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bus->remote_.sin_port = htons(options.local_port);
  if (::connect(bus->fd_, reinterpret_cast<const sockaddr*>(&bus->remote_), sizeof bus->remote_) !=
      0)
    return fail("udp bus: tap: connect " + holder + ": " + std::strerror(errno));
  bus->send_tap_command(tap::kTapJoin);
  const std::int64_t deadline = util::monotonic_now_ns() + options.tap_answer_ns;
  why = UdpOpenError::kNoTapServer;
  for (std::int64_t now = util::monotonic_now_ns(); now < deadline; now = util::monotonic_now_ns()) {
    pollfd p{bus->fd_, POLLIN, 0};
    ::poll(&p, 1, static_cast<int>((deadline - now) / 1'000'000) + 1);
    const ssize_t n = ::recv(bus->fd_, bus->rx_buf_.data(), bus->rx_buf_.size(), MSG_DONTWAIT);
    if (n < 0 && errno == ECONNREFUSED)
      return fail("udp bus: tap: nothing holds " + holder +
                  " (no process to listen to: open the bus without tap=1)");
    const std::uint8_t what =
        n > 0 ? tap_what(bus->rx_buf_.data(), static_cast<std::size_t>(n)) : 0;
    if (what == tap::kTapJoined) {
      bus->tap_renewed_ns_ = util::monotonic_now_ns();
      if (code) *code = UdpOpenError::kOk;
      return bus;
    }
    if (what == tap::kTapFull)
      return fail("udp bus: tap: the process holding " + holder + " already serves " +
                  std::to_string(tap::kMaxTaps) + " taps");
  }
  return fail("udp bus: tap: the process holding " + holder +
              " did not answer the tap request within " +
              std::to_string(options.tap_answer_ns / 1'000'000) +
              " ms: it does not serve read-only taps (a cannelloni bridge or another program; "
              "jointd and jointsim do)");
}

void UdpBus::send_tap_command(std::uint8_t command) {
  std::uint8_t b[kTapMessageSize];
  tap_message(b, command);
  ::send(fd_, b, sizeof b, MSG_DONTWAIT);
}

void UdpBus::on_tap_request(const sockaddr_in& from, std::uint8_t command) {
  const std::int64_t now = util::monotonic_now_ns();
  std::size_t i = 0;
  while (i < tap_count_ && (taps_[i].addr.sin_port != from.sin_port ||
                            taps_[i].addr.sin_addr.s_addr != from.sin_addr.s_addr))
    ++i;
  std::uint8_t answer = tap::kTapJoined;
  if (command == tap::kTapLeave) {
    if (i < tap_count_) taps_[i] = taps_[--tap_count_];
    return;
  }
  if (command != tap::kTapJoin) return;
  if (i == tap_count_) {
    if (tap_count_ < taps_.size())
      taps_[tap_count_++].addr = from;
    else
      answer = tap::kTapFull;
  }
  if (i < tap_count_) taps_[i].expires_ns = now + tap::kTapLeaseNs;
  std::uint8_t b[kTapMessageSize];
  tap_message(b, answer);
  ::sendto(fd_, b, sizeof b, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&from), sizeof from);
}

void UdpBus::forward_to_taps(const std::uint8_t* data, std::size_t n) {
  const std::int64_t now = util::monotonic_now_ns();
  for (std::size_t i = 0; i < tap_count_;) {
    if (now > taps_[i].expires_ns) {  // the tap stopped renewing: it is gone
      taps_[i] = taps_[--tap_count_];
      continue;
    }
    if (::sendto(fd_, data, n, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&taps_[i].addr),
                 sizeof taps_[i].addr) == static_cast<ssize_t>(n))
      ++datagrams_tapped_;
    ++i;
  }
}

UdpBus::~UdpBus() {
  if (fd_ < 0) return;
  if (options_.tap) send_tap_command(tap::kTapLeave);
  ::close(fd_);
}

BusResult UdpBus::send(const CanFrame& frame) {
  if (options_.tap) {  // a read-only tap never sends
    ++counters_.tx_errors;
    return BusResult::kError;
  }
  if (!valid(frame) || (frame.fd() && !options_.fd)) {
    ++counters_.tx_errors;
    return BusResult::kInvalidFrame;
  }
  if (!tx_open_) {
    writer_.begin(tx_seq_);
    tx_open_ = true;
  }
  if (!writer_.add(frame)) {
    // Datagram full: send what we have and start another.
    const BusResult r = flush();
    if (r != BusResult::kOk) return r;
    writer_.begin(tx_seq_);
    tx_open_ = true;
    if (!writer_.add(frame)) return BusResult::kInvalidFrame;
  }
  return BusResult::kOk;
}

BusResult UdpBus::flush() {
  if (!tx_open_ || writer_.empty()) return BusResult::kOk;
  const std::size_t n = writer_.finish();
  const std::uint16_t frames = writer_.count();
  tx_open_ = false;
  const ssize_t sent = ::sendto(fd_, tx_buf_.data(), n, MSG_DONTWAIT,
                                reinterpret_cast<const sockaddr*>(&remote_), sizeof remote_);
  if (sent < 0) {
    counters_.last_errno = errno;
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) {
      counters_.tx_would_block += frames;
      return BusResult::kWouldBlock;
    }
    // ECONNREFUSED: nobody listening yet — the frames are lost like on an unacknowledged bus.
    counters_.tx_errors += frames;
    return BusResult::kError;
  }
  ++tx_seq_;
  ++datagrams_sent_;
  counters_.tx_frames += frames;
  if (tap_count_ > 0) forward_to_taps(tx_buf_.data(), n);
  return BusResult::kOk;
}

void UdpBus::count_rx_state() {
  counters_.bus_off_events = tracker_.bus_off_events();
  counters_.restarts = tracker_.restarts();
}

BusResult UdpBus::receive(CanFrame& out, std::int64_t now_ns) {
  for (;;) {
    out.timestamp_ns = now_ns;
    if (reader_.next(out)) {
      out.timestamp_ns = now_ns;
      if (out.fd() && !options_.fd) {
        ++counters_.rx_malformed;
        continue;
      }
      if (out.error()) {
        ++counters_.error_frames;
        tracker_.on_error_frame(out);
        count_rx_state();
      } else if (!filters_pass(filters_, out)) {
        ++counters_.rx_filtered;
        continue;
      }
      ++counters_.rx_frames;
      return BusResult::kOk;
    }
    if (options_.tap && util::monotonic_now_ns() - tap_renewed_ns_ > tap::kTapRenewNs) {
      tap_renewed_ns_ = util::monotonic_now_ns();
      send_tap_command(tap::kTapJoin);
    }
    sockaddr_in from{};
    socklen_t from_len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, rx_buf_.data(), rx_buf_.size(), MSG_DONTWAIT,
                                 reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return BusResult::kWouldBlock;
      if (errno == ECONNREFUSED || errno == EINTR) continue;  // ICMP from an earlier send
      counters_.last_errno = errno;
      ++counters_.rx_errors;
      return BusResult::kError;
    }
    const std::size_t size = static_cast<std::size_t>(n);
    if (const std::uint8_t what = tap_what(rx_buf_.data(), size)) {
      if (!options_.tap) on_tap_request(from, what);  // a tap only hears answers: nothing to do
      continue;
    }
    const cannelloni::DecodeError e = reader_.open({rx_buf_.data(), size});
    if (e != cannelloni::DecodeError::kOk) {
      last_decode_error_ = e;
      ++counters_.rx_malformed;
      continue;
    }
    ++datagrams_received_;
    if (tap_count_ > 0) forward_to_taps(rx_buf_.data(), size);
    // A tap hears both peers' sequences interleaved: gaps mean nothing there.
    if (!options_.tap && have_rx_seq_ && reader_.seq_no() != static_cast<std::uint8_t>(rx_seq_ + 1))
      ++sequence_gaps_;
    have_rx_seq_ = true;
    rx_seq_ = reader_.seq_no();
  }
}

bool UdpBus::set_filters(std::span<const CanFilter> filters) {
  filters_.assign(filters.begin(), filters.end());
  return true;
}

}  // namespace jointd::can
