// CAN over UDP in the cannelloni format, so jointd and jointsim (or a cannelloni bridge to a real
// bus) exchange the very frames a real bus would carry. send() collects the frames of a cycle;
// flush() sends them as one datagram. Both sockets are non-blocking; a malformed datagram is
// dropped whole and counted. Only 127.0.0.0/8 addresses are accepted (project network rule).
//
// Read-only taps (jointctl canopen monitor/scan on a bus jointd holds): two cannelloni peers
// exchange unicast datagrams, so a third process cannot hear them (SO_REUSEPORT would steal
// datagrams, multicast leaves loopback rules behind). Instead the holder of a port serves taps:
// a tap binds a port of its own and sends a tap request (below) to the holder's local port; the
// holder answers, then forwards a copy of every datagram it sends and receives to each tap,
// until the tap leaves or stops renewing (kTapLeaseNs). A tap never sends frames. Serving costs
// the holder nothing until a tap registers, then one non-blocking sendto per datagram per tap.
//
// Tap request / answer (a jointd extension next to cannelloni's DATA; a cannelloni bridge drops
// it as a wrong op code): 6 bytes, version 2, op code kOpTap, 'T' 'A' 'P', then the command
// (kTapJoin, kTapLeave) or the answer (kTapJoined, kTapFull).
#pragma once

#include <netinet/in.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/bus.hpp"
#include "drivers/can/cannelloni_codec.hpp"

namespace jointd::can {

struct UdpBusOptions {
  std::string remote_host = "127.0.0.1";
  std::uint16_t remote_port = 0;
  std::uint16_t local_port = 0;  // 0: pick one (see local_port())
  bool fd = true;                // accept and send CAN FD frames
  // Open as a read-only tap of the process holding 127.0.0.1:local_port (which must answer the
  // tap request within tap_answer_ns); local_port is then the holder's, ours is picked.
  bool tap = false;
  std::int64_t tap_answer_ns = 500'000'000;
};

enum class UdpOpenError { kOk, kBadAddress, kAddressInUse, kSocketError, kNoTapServer };

namespace tap {
inline constexpr std::uint8_t kOpTap = 0x54;
inline constexpr std::uint8_t kTapJoin = 1, kTapLeave = 2, kTapJoined = 0x81, kTapFull = 0x82;
inline constexpr std::size_t kMaxTaps = 4;
inline constexpr std::int64_t kTapLeaseNs = 2'000'000'000;  // renewed every kTapRenewNs
inline constexpr std::int64_t kTapRenewNs = 500'000'000;
}  // namespace tap

class UdpBus final : public Bus {
 public:
  // Opens and binds; on failure returns nullptr and explains in *error.
  static std::unique_ptr<UdpBus> open(const UdpBusOptions& options, std::string* error,
                                      UdpOpenError* code = nullptr);
  ~UdpBus() override;
  UdpBus(const UdpBus&) = delete;
  UdpBus& operator=(const UdpBus&) = delete;

  BusResult send(const CanFrame& frame) override;
  BusResult flush() override;
  BusResult receive(CanFrame& out, std::int64_t now_ns) override;
  bool set_filters(std::span<const CanFilter> filters) override;
  BusState state() const override { return tracker_.state(); }
  const BusCounters& counters() const override { return counters_; }
  std::string_view name() const override { return name_; }
  bool fd_enabled() const override { return options_.fd; }
  int wait_fd() const override { return fd_; }

  std::uint16_t local_port() const { return bound_port_; }
  std::uint64_t datagrams_sent() const { return datagrams_sent_; }
  std::uint64_t datagrams_received() const { return datagrams_received_; }
  // Sequence gaps seen on receive (a lost or reordered datagram).
  std::uint64_t sequence_gaps() const { return sequence_gaps_; }
  cannelloni::DecodeError last_decode_error() const { return last_decode_error_; }
  bool is_tap() const { return options_.tap; }
  // Taps being served now, and datagrams forwarded to them.
  std::size_t taps() const { return tap_count_; }
  std::uint64_t datagrams_tapped() const { return datagrams_tapped_; }

 private:
  UdpBus() = default;
  void count_rx_state();
  // Holder side: a tap request from `from` (registers, renews or drops it, and answers).
  void on_tap_request(const sockaddr_in& from, std::uint8_t command);
  void forward_to_taps(const std::uint8_t* data, std::size_t n);
  // Tap side: join (or renew) with the holder.
  void send_tap_command(std::uint8_t command);

  struct TapPeer {
    sockaddr_in addr{};
    std::int64_t expires_ns = 0;  // CLOCK_MONOTONIC, not the caller's (maybe virtual) time
  };

  UdpBusOptions options_;
  std::string name_;
  int fd_ = -1;
  sockaddr_in remote_{};
  std::uint16_t bound_port_ = 0;
  std::vector<CanFilter> filters_;

  std::array<std::uint8_t, cannelloni::kMaxDatagram> tx_buf_{};
  cannelloni::DatagramWriter writer_{tx_buf_};
  std::uint8_t tx_seq_ = 0;
  bool tx_open_ = false;

  std::array<std::uint8_t, 65536> rx_buf_{};
  cannelloni::DatagramReader reader_;
  bool have_rx_seq_ = false;
  std::uint8_t rx_seq_ = 0;

  std::array<TapPeer, tap::kMaxTaps> taps_{};
  std::size_t tap_count_ = 0;
  std::uint64_t datagrams_tapped_ = 0;
  std::int64_t tap_renewed_ns_ = 0;

  BusStateTracker tracker_;
  BusCounters counters_;
  std::uint64_t datagrams_sent_ = 0, datagrams_received_ = 0, sequence_gaps_ = 0;
  cannelloni::DecodeError last_decode_error_ = cannelloni::DecodeError::kOk;
};

// True for a dotted IPv4 address in 127.0.0.0/8 (or "localhost").
bool is_loopback_host(const std::string& host, in_addr* out = nullptr);

}  // namespace jointd::can
