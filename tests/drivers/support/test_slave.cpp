#include "tests/drivers/support/test_slave.hpp"

#include <algorithm>
#include <array>
#include <string_view>

namespace jointd::test {

namespace {
// The rig's own plant step (rig/sim RigOptions): the node's inner loops are tuned for it, and a
// longer step (a real-time server that fell behind) would make them unstable.
constexpr std::int64_t kStepNs = 500'000;

rig::DriveNodeOptions node_options(const TestSlaveOptions& o) {
  rig::DriveNodeOptions n;
  n.node = o.node;
  n.device_type = o.device_type;
  n.device_name = o.device_name;
  n.vendor = o.vendor;
  n.product = o.product;
  n.revision = o.revision;
  n.serial = o.serial;
  n.heartbeat_ms = o.heartbeat_ms;
  // A writable manufacturer string, for segmented SDO downloads (added over the rig's objects).
  rig::ObjectEntry user;
  user.index = 0x2000;
  user.type = rig::DataType::kString;
  user.access = rig::Access::kRw;
  const std::string_view text = "initial user data";
  std::copy(text.begin(), text.end(), user.text.begin());
  user.text_len = static_cast<std::uint8_t>(text.size());
  n.dictionary.push_back(user);
  return n;
}
}  // namespace

TestSlave::TestSlave(const TestSlaveOptions& options) : node_(node_options(options), plant_) {}

std::vector<std::uint8_t> TestSlave::get(std::uint16_t index, std::uint8_t sub) const {
  const rig::ObjectEntry* e = node_.od().find(index, sub);
  if (!e) return {};
  std::array<std::uint8_t, 64> bytes{};
  const std::size_t n = node_.od().read_bytes(*e, bytes);
  return {bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n)};
}

TestSlave& TestSlaveSet::add(const TestSlaveOptions& options) {
  slaves_.push_back(std::make_unique<TestSlave>(options));
  return *slaves_.back();
}

void TestSlaveSet::step_all(std::int64_t now_ns, double h) {
  for (auto& s : slaves_) s->drive().step(now_ns, h, bus_);
}

void TestSlaveSet::pump(std::int64_t now_ns) {
  // The time since the last pump, in plant steps; the last step is taken after the frames, so
  // what they ask for (a controlword latched at SYNC) takes effect within this pump.
  std::int64_t t = last_ns_ < 0 ? now_ns : last_ns_;
  while (now_ns - t > kStepNs) {
    t += kStepNs;
    step_all(t, static_cast<double>(kStepNs) * 1e-9);
  }
  // A node boots at its first step or frame, whichever comes first (booted before it answers).
  can::CanFrame f;
  while (bus_.receive(f, now_ns) == can::BusResult::kOk)
    for (auto& s : slaves_) s->drive().on_frame(f, now_ns, bus_);
  step_all(now_ns, static_cast<double>(now_ns - t) * 1e-9);
  last_ns_ = now_ns;
  bus_.flush();
}

}  // namespace jointd::test
