#include "daemon/recorder.hpp"

namespace jointd::daemon {

void Recorder::push(const protocol::Status& s) noexcept {
  if (ring_.push(record_sample(s)))
    pushed_.fetch_add(1, std::memory_order_relaxed);
  else
    dropped_.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace jointd::daemon
