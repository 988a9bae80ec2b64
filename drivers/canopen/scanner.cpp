#include "drivers/canopen/scanner.hpp"

#include <cstdio>

#include "drivers/canopen/cob_id.hpp"
#include "drivers/canopen/heartbeat.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/cia408/objects.hpp"

namespace jointd::canopen {

Scanner::Scanner(ScanOptions options) : options_(std::move(options)) {
  heard_.fill(NmtState::kUnknown);
  if (options_.nodes.empty())
    for (int n = 1; n <= kMaxNodeId; ++n) options_.nodes.push_back(static_cast<std::uint8_t>(n));
  nodes_.resize(options_.nodes.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    nodes_[i].entry.node = options_.nodes[i];
    nodes_[i].sdo.configure(options_.nodes[i], options_.timing);
  }
}

void Scanner::on_frame(const can::CanFrame& f, std::int64_t now_ns) {
  Heartbeat hb;
  if (decode_heartbeat(f, &hb) == DecodeResult::kOk) {
    heard_[hb.node] = hb.state == NmtState::kBootUp ? NmtState::kPreOperational : hb.state;
    return;
  }
  const FrameClass c = classify(f);
  if (c.kind != FrameKind::kSdoResponse) return;
  for (Node& n : nodes_)
    if (n.entry.node == c.node) n.sdo.on_frame(f, now_ns);
}

void Scanner::step(std::int64_t now_ns, can::Bus& bus) {
  static constexpr int kDone = 7;
  static constexpr std::uint16_t kIndex[kDone] = {0x1000, 0x1008, 0x1018, 0x1018,
                                                  0x1018, 0x1018, 0x6041};
  static constexpr std::uint8_t kSub[kDone] = {0, 0, 1, 2, 3, 4, 0};
  for (Node& n : nodes_) {
    if (n.absent || n.step >= kDone) continue;
    if (!n.started) {
      n.sdo.upload(kIndex[n.step], kSub[n.step], now_ns);
      n.started = true;
    } else if (n.sdo.finished()) {
      const SdoState st = n.sdo.state();
      if (n.step == 0 && st == SdoState::kFailed) {
        n.absent = true;  // no answer: nobody there
      } else {
        n.present = true;
        if (st == SdoState::kDone) {
          const std::uint32_t v = n.sdo.data_u32();
          switch (n.step) {
            case 0:
              n.entry.device_type = v;
              break;
            case 1: {
              const auto d = n.sdo.data();
              n.entry.device_name.assign(d.begin(), d.end());
              while (!n.entry.device_name.empty() && n.entry.device_name.back() == '\0')
                n.entry.device_name.pop_back();
              break;
            }
            case 2:
              n.entry.vendor = v;
              n.entry.has_identity = true;
              break;
            case 3:
              n.entry.product = v;
              break;
            case 4:
              n.entry.revision = v;
              break;
            case 5:
              n.entry.serial = v;
              break;
            case 6:
              n.entry.status_word = static_cast<std::uint16_t>(v);
              n.entry.has_status_word = true;
              break;
            default:
              break;
          }
        } else {
          char b[160];
          std::snprintf(b, sizeof b, "%s0x%04X:%u: %s 0x%08X %s", n.entry.notes.empty() ? "" : "; ",
                        kIndex[n.step], kSub[n.step], st == SdoState::kAborted ? "abort" : "failed",
                        n.sdo.abort_code(),
                        std::string(sdo_abort_text(n.sdo.abort_code())).c_str());
          n.entry.notes += b;
          if (n.step == 2) n.step = 5;  // no identity object: skip the other subs
        }
        ++n.step;
        // Only a valve is asked for its device status word (its state names it in the scan).
        if (n.step == 6 && (n.entry.device_type & 0xFFFF) != cia408::kProfile) n.step = kDone;
        n.sdo.reset();
        n.started = false;
        if (n.step < kDone) {
          n.sdo.upload(kIndex[n.step], kSub[n.step], now_ns);
          n.started = true;
        }
      }
    }
    can::CanFrame f;
    while (n.sdo.poll(now_ns, &f)) bus.send(f);
  }
  bus.flush();
  bool all = true;
  for (const Node& n : nodes_) all = all && (n.absent || n.step >= kDone);
  if (all && done_at_ns_ < 0) done_at_ns_ = now_ns;
  if (done_at_ns_ >= 0 && now_ns - done_at_ns_ >= options_.listen_ns) listening_done_ = true;
}

bool Scanner::finished() const {
  return listening_done_;
}

std::vector<ScanEntry> Scanner::results() const {
  std::vector<ScanEntry> r;
  for (const Node& n : nodes_) {
    if (!n.present) continue;
    ScanEntry e = n.entry;
    e.nmt = heard_[n.entry.node];
    r.push_back(std::move(e));
  }
  return r;
}

}  // namespace jointd::canopen
