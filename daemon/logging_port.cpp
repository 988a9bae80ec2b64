#include "daemon/logging_port.hpp"

#include "daemon/api/command_check.hpp"

namespace jointd::daemon {

bool LoggingPort::pop_event(Event& out) {
  if (!inner_.pop_event(out)) return false;
  std::fprintf(log_, "jointd: t=%.3f %s\n", static_cast<double>(out.stamp_ns - origin_ns_) * 1e-9,
               describe(out, inner_.info()).c_str());
  std::fflush(log_);
  return true;
}

std::optional<CommandAck> LoggingPort::submit(const Command& c) {
  auto refused = inner_.submit(c);
  if (refused)
    std::fprintf(log_, "jointd: command %llu (%s) refused: %s\n",
                 static_cast<unsigned long long>(c.id), std::string(to_string(c.kind)).c_str(),
                 describe(*refused, inner_.info()).c_str());
  return refused;
}

bool LoggingPort::pop_ack(CommandAck& out) {
  if (!inner_.pop_ack(out)) return false;
  std::fprintf(log_, "jointd: command %llu %s\n", static_cast<unsigned long long>(out.id),
               out.accepted() ? "accepted" : ("refused: " + describe(out, inner_.info())).c_str());
  std::fflush(log_);
  return true;
}

}  // namespace jointd::daemon
