#include "daemon/params/parameter_port.hpp"

#include <algorithm>

namespace jointd::daemon {

bool ParameterPort::pop_ack(protocol::CommandAck& out) {
  if (!controller_.pop_ack(out)) return false;
  live_.on_ack(out);
  return true;
}

std::optional<protocol::CommandAck> ParameterPort::set_parameter(std::uint64_t id,
                                                                 std::string_view name,
                                                                 std::string_view text,
                                                                 std::string& why) {
  const std::optional<ParamChange> change = live_.prepare(name, text, why);
  if (!change) {
    protocol::CommandAck a;
    a.id = id;
    a.code = protocol::AckCode::kInvalidParameter;
    const std::size_t n = std::min(why.size(), a.text.size() - 1);
    std::copy_n(why.begin(), n, a.text.begin());
    return a;
  }
  if (std::optional<protocol::CommandAck> busy = controller_.submit_change(id, *change))
    return busy;
  live_.begin(id, *change);
  return std::nullopt;
}

}  // namespace jointd::daemon
