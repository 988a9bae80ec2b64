// Finds the nodes on a bus for commissioning (jointctl canopen scan): asks every candidate node
// for 0x1000 by SDO at once; the nodes that answer are then read for 0x1008 device name and the
// 0x1018 identity, and a CiA 408 valve (0x1000 low word 408) for its device status word 0x6041
// (its device state machine's state, drivers/cia408/device_state.hpp). NMT state comes from the
// heartbeats heard meanwhile. Absent nodes simply time out (one SDO timeout, no retries by
// default). A state machine driven by frames and time.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "drivers/can/bus.hpp"
#include "drivers/canopen/nmt.hpp"
#include "drivers/canopen/sdo_client.hpp"

namespace jointd::canopen {

struct ScanOptions {
  std::vector<std::uint8_t> nodes;  // empty: 1..127
  SdoTiming timing{50'000'000, 0};
  std::int64_t listen_ns = 0;  // keep listening for heartbeats this long after the last answer
};

struct ScanEntry {
  std::uint8_t node = 0;
  NmtState nmt = NmtState::kUnknown;
  std::uint32_t device_type = 0;
  std::string device_name;
  bool has_identity = false;
  std::uint32_t vendor = 0, product = 0, revision = 0, serial = 0;
  bool has_status_word = false;  // read (a CiA 408 valve)
  std::uint16_t status_word = 0;
  std::string notes;  // objects that could not be read, and why
};

class Scanner {
 public:
  explicit Scanner(ScanOptions options);
  void on_frame(const can::CanFrame& f, std::int64_t now_ns);
  void step(std::int64_t now_ns, can::Bus& bus);
  bool finished() const;
  // Nodes that answered, by id.
  std::vector<ScanEntry> results() const;
  std::size_t candidates() const { return nodes_.size(); }

 private:
  struct Node {
    ScanEntry entry;
    SdoClient sdo;
    int step = 0;  // 0 device type, 1 name, 2..5 identity, 6 status word (valves), 7 done
    bool present = false, absent = false, started = false;
  };
  ScanOptions options_;
  std::vector<Node> nodes_;
  std::array<NmtState, 128> heard_{};
  std::int64_t done_at_ns_ = -1;
  bool listening_done_ = false;
};

}  // namespace jointd::canopen
