#include "rig/sim/rig.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "drivers/canopen/emcy.hpp"
#include "drivers/util/pacer.hpp"

namespace jointd::rig {

namespace {
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
std::int64_t seconds_to_ns(double s) {
  return static_cast<std::int64_t>(std::llround(s * 1e9));
}
}  // namespace

bool Rig::Tap::lose() {
  if (loss_p_ <= 0.0) return false;
  const double u = static_cast<double>(splitmix64(rng_) >> 11) * 0x1.0p-53;
  return u < loss_p_;
}

can::BusResult Rig::Tap::send(const can::CanFrame& frame) {
  if (bus_off_) {
    ++counters_.dropped_bus_off;
    return can::BusResult::kOk;  // the node's controller is off the bus: the frame never appears
  }
  if (lose()) {
    ++counters_.lost;
    return can::BusResult::kOk;
  }
  if (delay_ns_ > 0) {
    if (count_ < delayed_.size()) {
      delayed_[(head_ + count_) % delayed_.size()] = {now_ns_ + delay_ns_, frame};
      ++count_;
      ++counters_.delayed;
      return can::BusResult::kOk;
    }
    ++counters_.delay_overflow;
  }
  return bus_.send(frame);
}

can::BusResult Rig::Tap::flush() {
  while (count_ > 0 && delayed_[head_].release_ns <= now_ns_) {
    if (!bus_off_) bus_.send(delayed_[head_].frame);
    head_ = (head_ + 1) % delayed_.size();
    --count_;
  }
  return bus_.flush();
}

can::BusResult Rig::Tap::receive(can::CanFrame& out, std::int64_t now_ns) {
  for (;;) {
    const can::BusResult r = bus_.receive(out, now_ns);
    if (r != can::BusResult::kOk) return r;
    if (bus_off_) {
      ++counters_.dropped_bus_off;
      continue;
    }
    if (lose()) {
      ++counters_.lost;
      continue;
    }
    return r;
  }
}

Rig::Rig(can::Bus& bus, RigOptions options)
    : options_(options), tap_(std::make_unique<Tap>(bus, options.seed)) {
  if (!(options_.step_s > 0.0) || options_.step_s > 0.1)
    throw std::invalid_argument("rig step must be in (0, 0.1] s");
  step_ns_ = seconds_to_ns(options_.step_s);
  tap_->delayed_.resize(Tap::kDelayCapacity);
}

Rig::~Rig() = default;

DriveNode& Rig::add_node(DriveNodeOptions options, std::unique_ptr<AxisPlant> plant) {
  if (!plant) throw std::invalid_argument("rig node needs a plant");
  if (find_node(options.node))
    throw std::invalid_argument("node id " + std::to_string(options.node) + " used twice");
  Slot s;
  s.owned = std::move(plant);
  s.plant = s.owned.get();
  s.node = std::make_unique<DriveNode>(std::move(options), *s.plant);
  nodes_.push_back(std::move(s));
  return *nodes_.back().node;
}

DriveNode& Rig::add_node(DriveNodeOptions options, AxisPlant& plant) {
  if (find_node(options.node))
    throw std::invalid_argument("node id " + std::to_string(options.node) + " used twice");
  Slot s;
  s.plant = &plant;
  s.node = std::make_unique<DriveNode>(std::move(options), plant);
  nodes_.push_back(std::move(s));
  return *nodes_.back().node;
}

DriveNode* Rig::find_node(std::uint8_t id) {
  for (auto& s : nodes_)
    if (s.node->node() == id) return s.node.get();
  return nullptr;
}

void Rig::add_fault(const FaultSpec& f) {
  const bool needs_node = f.kind == FaultKind::kDriveFault || f.kind == FaultKind::kSilent ||
                          f.kind == FaultKind::kEncoderJump || f.kind == FaultKind::kLockedRotor ||
                          f.kind == FaultKind::kValveSaturation || f.kind == FaultKind::kReboot ||
                          f.kind == FaultKind::kSupplyLoss || f.kind == FaultKind::kValveStuck ||
                          f.kind == FaultKind::kTransducerFailure;
  if (needs_node && !find_node(f.node))
    throw std::invalid_argument("fault '" + f.text + "': no node " + std::to_string(f.node) +
                                " on this rig");
  faults_.push_back(f);
  fault_state_.push_back(0);
  log_.reserve(faults_.size() * 2);  // the cycle never grows the log
}

std::string Rig::describe(const FaultEvent& e) const {
  char head[48];
  std::snprintf(head, sizeof head, "t=%.6f %s ", static_cast<double>(e.t_ns) * 1e-9,
                e.begin ? "start" : "end");
  const FaultSpec& f = faults_[e.fault];
  return head + (f.text.empty() ? std::string(to_string(f.kind)) : f.text);
}

void Rig::apply(const FaultSpec& f, bool begin) {
  DriveNode* n = find_node(f.node);
  AxisPlant* plant = nullptr;
  for (auto& s : nodes_)
    if (s.node.get() == n) plant = s.plant;
  switch (f.kind) {
    case FaultKind::kDriveFault:
      if (begin)
        n->inject_fault(f.code, now_ns_, *tap_);
      else
        n->clear_fault_cause();  // the cause is gone; a fault reset now succeeds
      break;
    case FaultKind::kSilent:
      n->set_silent(begin);
      break;
    case FaultKind::kFrameLoss:
      tap_->loss_p_ = begin ? f.probability : 0.0;
      break;
    case FaultKind::kFrameDelay:
      tap_->delay_ns_ = begin ? seconds_to_ns(f.delay_ms * 1e-3) : 0;
      break;
    case FaultKind::kBusOff:
      tap_->bus_off_ = begin;
      // CiA 301: a node back from bus-off says so (EMCY 0x8140 "recovered from bus off").
      if (!begin)
        for (auto& s : nodes_)
          s.node->report_emcy(canopen::kEmcyRecoveredFromBusOff, now_ns_, *tap_);
      break;
    case FaultKind::kEncoderJump:
      if (begin) n->add_encoder_offset(f.counts);
      break;
    case FaultKind::kLockedRotor:
      plant->set_locked(begin);
      break;
    case FaultKind::kValveSaturation:
      plant->set_valve_saturated(begin);
      break;
    case FaultKind::kReboot:
      if (begin)
        n->power_off();
      else
        n->power_on(now_ns_, *tap_);
      break;
    case FaultKind::kSupplyLoss:
      plant->set_supply_lost(begin);
      break;
    case FaultKind::kValveStuck:
      plant->set_spool_stuck(begin);
      break;
    case FaultKind::kTransducerFailure:
      n->set_transducer_failed(begin);
      break;
  }
}

void Rig::run_faults() {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultSpec& f = faults_[i];
    const std::int64_t start = seconds_to_ns(f.t);
    if (fault_state_[i] == 0 && now_ns_ >= start) {
      fault_state_[i] = 1;
      apply(f, true);
      log_.push_back({now_ns_, i, true});
    }
    if (fault_state_[i] == 1 && f.duration >= 0 && now_ns_ >= start + seconds_to_ns(f.duration)) {
      fault_state_[i] = 2;
      apply(f, false);
      log_.push_back({now_ns_, i, false});
    }
  }
}

void Rig::substep(double h) {
  now_ns_ += step_ns_;
  tap_->now_ns_ = now_ns_;
  run_faults();
  can::CanFrame f;
  while (tap_->receive(f, now_ns_) == can::BusResult::kOk)
    for (auto& s : nodes_) s.node->on_frame(f, now_ns_, *tap_);
  for (auto& s : nodes_) s.node->step(now_ns_, h, *tap_);
  if (!shared_.empty()) {
    for (SharedPlant* p : shared_) p->advance(h);
    for (auto& s : nodes_) s.node->refresh_actuals();
  }
  tap_->flush();
}

void Rig::step(double dt) {
  const auto n = std::max<std::int64_t>(1, std::llround(dt / options_.step_s));
  for (std::int64_t i = 0; i < n; ++i) substep(options_.step_s);
}

RealtimeStats Rig::run_realtime(double period, const std::atomic<bool>& stop, double duration) {
  RealtimeStats st;
  // The rig's time keeps to the wall's: a late cycle runs at once (catching up).
  util::Pacer pacer(seconds_to_ns(period), util::WhenBehind::kCatchUp);
  const std::int64_t end_ns = duration < 0 ? -1 : now_ns_ + seconds_to_ns(duration);
  while (!stop.load(std::memory_order_relaxed) && (end_ns < 0 || now_ns_ < end_ns)) {
    step(period);
    ++st.cycles;
    const util::CycleTiming t = pacer.wait();
    if (t.overrun) st.max_late_ns = std::max(st.max_late_ns, t.latency_ns);
  }
  st.overruns = pacer.overruns();
  return st;
}

}  // namespace jointd::rig
