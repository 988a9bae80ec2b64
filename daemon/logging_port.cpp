#include "daemon/logging_port.hpp"

#include <algorithm>

#include "daemon/command_check.hpp"
#include "drivers/util/clock.hpp"

namespace jointd::daemon {

bool LoggingPort::pop_event(protocol::Event& out) {
  if (!inner_.pop_event(out)) return false;
  std::fprintf(log_, "jointd: t=%.3f %s\n", static_cast<double>(out.stamp_ns - origin_ns_) * 1e-9,
               describe(out, inner_.info()).c_str());
  std::fflush(log_);
  return true;
}

CommandJournal::CommandJournal(std::FILE* log, Limits limits) : log_(log), limits_(limits) {}

void CommandJournal::on_ack(const protocol::CommandAck& ack, const std::string& reason) {
  record(ack, reason, util::monotonic_now_ns());
}

void CommandJournal::on_turn() {
  flush(util::monotonic_now_ns());
}

void CommandJournal::record(const protocol::CommandAck& ack, const std::string& reason,
                            std::int64_t now_ns) {
  ++outcomes_;
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(ack.code), kKinds - 1);
  Kind& kind = kinds_[k];
  if ((kind.lines == 0 && kind.folded == 0) || now_ns - kind.window_start_ns >= limits_.window_ns) {
    summarize(k);
    kind.window_start_ns = now_ns;
  }
  if (kind.lines >= limits_.lines_per_window) {
    ++kind.folded;
    return;
  }
  ++kind.lines;
  if (ack.accepted())
    std::fprintf(log_, "jointd: command %llu accepted\n", static_cast<unsigned long long>(ack.id));
  else
    std::fprintf(log_, "jointd: command %llu refused (%s): %s\n",
                 static_cast<unsigned long long>(ack.id), std::string(to_string(ack.code)).c_str(),
                 reason.c_str());
  std::fflush(log_);
}

void CommandJournal::summarize(std::size_t k) {
  Kind& kind = kinds_[k];
  if (kind.folded > 0) {
    const auto code = static_cast<protocol::AckCode>(k);
    if (code == protocol::AckCode::kAccepted)
      std::fprintf(log_, "jointd: ... and %llu more commands accepted\n",
                   static_cast<unsigned long long>(kind.folded));
    else
      std::fprintf(log_, "jointd: ... and %llu more refusals of kind %s\n",
                   static_cast<unsigned long long>(kind.folded),
                   std::string(to_string(code)).c_str());
    std::fflush(log_);
  }
  kind.lines = 0;
  kind.folded = 0;
}

void CommandJournal::flush(std::int64_t now_ns) {
  for (std::size_t k = 0; k < kKinds; ++k) {
    const Kind& kind = kinds_[k];
    if (kind.folded > 0 && now_ns - kind.window_start_ns >= limits_.window_ns) summarize(k);
  }
}

void CommandJournal::flush_all() {
  for (std::size_t k = 0; k < kKinds; ++k)
    if (kinds_[k].folded > 0) summarize(k);
}

}  // namespace jointd::daemon
