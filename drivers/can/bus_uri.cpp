#include "drivers/can/bus_uri.hpp"

#include <charconv>
#include <cstdio>

#include "drivers/can/loopback_bus.hpp"
#include "drivers/can/socketcan_bus.hpp"
#include "drivers/can/udp_bus.hpp"

namespace jointd::can {

namespace {

bool parse_port(std::string_view s, std::uint16_t* out) {
  unsigned v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || v == 0 || v > 65535) return false;
  *out = static_cast<std::uint16_t>(v);
  return true;
}

bool parse_bool(std::string_view s, bool* out) {
  if (s == "1" || s == "true" || s == "yes") return *out = true, true;
  if (s == "0" || s == "false" || s == "no") return *out = false, true;
  return false;
}

}  // namespace

std::optional<BusUri> parse_bus_uri(std::string_view uri, std::string* error) {
  auto fail = [&](const std::string& what) -> std::optional<BusUri> {
    if (error)
      *error = "bus URI '" + std::string(uri) + "': " + what +
               " (forms: socketcan://can0, udp://127.0.0.1:15001?local=15000, loopback://NAME)";
    return std::nullopt;
  };
  BusUri out;
  out.text = std::string(uri);
  const std::size_t sep = uri.find("://");
  if (sep == std::string_view::npos) return fail("missing scheme");
  const std::string_view scheme = uri.substr(0, sep);
  std::string_view rest = uri.substr(sep + 3);
  std::string_view query;
  if (const std::size_t q = rest.find('?'); q != std::string_view::npos) {
    query = rest.substr(q + 1);
    rest = rest.substr(0, q);
  }
  if (scheme == "socketcan") {
    out.kind = BusUri::Kind::kSocketCan;
  } else if (scheme == "udp") {
    out.kind = BusUri::Kind::kUdp;
    out.fd = true;
  } else if (scheme == "loopback") {
    out.kind = BusUri::Kind::kLoopback;
    out.fd = true;
  } else {
    return fail("unknown scheme '" + std::string(scheme) + "'");
  }
  if (rest.empty()) return fail("missing interface, host or name after '://'");

  bool have_local = false;
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view kv = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
    const std::size_t eq = kv.find('=');
    if (eq == std::string_view::npos)
      return fail("query item '" + std::string(kv) + "' has no '='");
    const std::string_view key = kv.substr(0, eq), value = kv.substr(eq + 1);
    if (key == "local" && out.kind == BusUri::Kind::kUdp) {
      if (!parse_port(value, &out.local_port))
        return fail("local port '" + std::string(value) + "' is not 1..65535");
      have_local = true;
    } else if (key == "tap") {
      if (!parse_bool(value, &out.tap))
        return fail("tap must be 0 or 1, got '" + std::string(value) + "'");
    } else if (key == "fd") {
      if (!parse_bool(value, &out.fd))
        return fail("fd must be 0 or 1, got '" + std::string(value) + "'");
    } else {
      return fail("unknown option '" + std::string(key) + "'");
    }
  }

  if (out.kind == BusUri::Kind::kUdp) {
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string_view::npos) return fail("missing ':REMOTE_PORT'");
    out.name = std::string(rest.substr(0, colon));
    if (!parse_port(rest.substr(colon + 1), &out.remote_port))
      return fail("remote port '" + std::string(rest.substr(colon + 1)) + "' is not 1..65535");
    if (!is_loopback_host(out.name))
      return fail("remote host '" + out.name + "' is not in 127.0.0.0/8 (only loopback allowed)");
    if (!have_local) return fail("missing '?local=LOCAL_PORT'");
  } else {
    out.name = std::string(rest);
    if (out.kind == BusUri::Kind::kSocketCan && out.name.size() >= 16)
      return fail("interface name longer than 15 characters");
  }
  return out;
}

std::unique_ptr<Bus> open_bus(const BusUri& uri, std::string* error, bool* in_use) {
  if (in_use) *in_use = false;
  switch (uri.kind) {
    case BusUri::Kind::kSocketCan: {
      SocketCanOptions o;
      o.interface = uri.name;
      o.fd = uri.fd;
      return SocketCanBus::open(o, error);
    }
    case BusUri::Kind::kUdp: {
      UdpBusOptions o;
      o.remote_host = uri.name;
      o.remote_port = uri.remote_port;
      o.local_port = uri.local_port;
      o.fd = uri.fd;
      o.tap = uri.tap;
      UdpOpenError code = UdpOpenError::kOk;
      auto bus = UdpBus::open(o, error, &code);
      if (in_use) *in_use = code == UdpOpenError::kAddressInUse;
      return bus;
    }
    case BusUri::Kind::kLoopback:
      return std::make_unique<LoopbackBus>(uri.name, uri.fd);
  }
  return nullptr;
}

std::unique_ptr<Bus> open_bus(std::string_view uri, std::string* error) {
  const auto parsed = parse_bus_uri(uri, error);
  if (!parsed) return nullptr;
  return open_bus(*parsed, error);
}

std::string mirrored_uri(const BusUri& uri) {
  if (uri.kind != BusUri::Kind::kUdp) return uri.text;
  char buf[320];
  const std::size_t fd = uri.text.find("fd=");
  std::snprintf(buf, sizeof buf, "udp://%s:%u?local=%u%s%s", uri.name.c_str(),
                static_cast<unsigned>(uri.local_port), static_cast<unsigned>(uri.remote_port),
                fd != std::string::npos ? "&" : "",
                fd != std::string::npos ? uri.text.substr(fd, 4).c_str() : "");
  return buf;
}

}  // namespace jointd::can
