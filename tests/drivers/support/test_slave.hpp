// An in-process CiA 301/402 slave for the protocol tests, written from the standards' tables
// (not from the master's code): object dictionary, SDO server (expedited + segmented, aborts),
// NMT with boot-up, heartbeat producer (0x1017) and consumer (0x1016: stops the drive when the
// master goes silent), PDOs from the mapping objects (synchronous RPDOs applied at SYNC, TPDOs
// sent after SYNC), the drive-side CiA 402 power state machine, a trivial plant, EMCY, and fault
// injection. Runs in virtual time: on_frame() and step() take the time; frames go out on a Bus.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/bus.hpp"
#include "drivers/canopen/nmt.hpp"
#include "drivers/cia402/power_state.hpp"

namespace jointd::test {

struct TestSlaveOptions {
  std::uint8_t node = 1;
  std::uint32_t device_type = 0x00020192;  // CiA 402, servo drive
  std::string device_name = "jointd test servo";
  std::uint32_t vendor = 0x000004D2, product = 0x00001A02, revision = 0x00010003, serial = 1;
  bool send_boot_up_at_power_on = true;
  int quick_stop_cycles = 3;       // SYNCs a quick-stop ramp takes
  std::uint16_t heartbeat_ms = 0;  // 0x1017 default (restored on reset communication)
};

class TestSlave {
 public:
  explicit TestSlave(TestSlaveOptions options);

  // A frame from the bus (including the slave's neighbours' frames); responses go to `out`.
  void on_frame(const can::CanFrame& f, std::int64_t now_ns, can::Bus& out);
  // Timers: heartbeat producer, heartbeat consumer, power-on boot-up.
  void step(std::int64_t now_ns, can::Bus& out);
  // Powers the node on (boot-up, once) — before it hears any frame, as a real node does.
  void power_on(std::int64_t now_ns, can::Bus& out);

  // Fault injection.
  void inject_fault(std::uint16_t emcy_code, std::int64_t now_ns, can::Bus& out);
  void clear_fault_cause() { fault_cause_ = false; }
  void set_silent(bool silent) { silent_ = silent; }  // a dead node: sends nothing at all
  // Object-specific SDO abort (e.g. pretend 0x6060 does not exist).
  void abort_access(std::uint16_t index, std::uint32_t code) { forced_aborts_[index] = code; }
  void set_following_error(bool on) { following_error_ = on; }

  // Object dictionary access for tests (little-endian bytes).
  bool has(std::uint16_t index, std::uint8_t sub) const;
  std::vector<std::uint8_t> get(std::uint16_t index, std::uint8_t sub) const;
  std::uint32_t get_u32(std::uint16_t index, std::uint8_t sub) const;
  void set(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t> value,
           bool writable = true);
  void set_u(std::uint16_t index, std::uint8_t sub, std::uint32_t v, int bytes,
             bool writable = true);

  std::uint8_t node() const { return opt_.node; }
  canopen::NmtState nmt() const { return nmt_; }
  cia402::PowerState power() const { return power_; }
  std::uint16_t statusword() const;
  std::int32_t position() const { return position_; }
  std::int32_t velocity() const { return velocity_; }
  std::int16_t torque() const { return torque_; }
  std::int8_t mode() const { return mode_; }
  std::uint64_t rpdos_applied() const { return rpdos_applied_; }
  std::uint64_t tpdos_sent() const { return tpdos_sent_; }
  std::uint64_t syncs() const { return syncs_; }
  bool master_lost() const { return master_lost_; }
  std::uint64_t sdo_requests() const { return sdo_requests_; }

 private:
  struct Entry {
    std::vector<std::uint8_t> value;
    bool writable = true;
  };
  static std::uint32_t key(std::uint16_t i, std::uint8_t s) { return (std::uint32_t{i} << 8) | s; }
  void send(can::Bus& out, const can::CanFrame& f);
  void reset_communication(std::int64_t now_ns, can::Bus& out);
  void install_defaults();
  void on_sdo(const can::CanFrame& f, can::Bus& out);
  void sdo_abort(can::Bus& out, std::uint16_t index, std::uint8_t sub, std::uint32_t code);
  std::uint32_t check_write(std::uint16_t index, std::uint8_t sub,
                            const std::vector<std::uint8_t>& v);
  void on_sync(std::int64_t now_ns, can::Bus& out);
  void apply_controlword(std::uint16_t cw, std::int64_t now_ns, can::Bus& out);
  void apply_rpdo(int k, const can::CanFrame& f);
  void send_tpdo(int k, can::Bus& out, std::int64_t now_ns);
  std::int64_t object_value(std::uint16_t index, std::uint8_t sub) const;
  void store_object(std::uint16_t index, std::uint8_t sub, std::int64_t v, int bits);

  TestSlaveOptions opt_;
  std::map<std::uint32_t, Entry> od_;
  std::map<std::uint16_t, std::uint32_t> forced_aborts_;
  canopen::NmtState nmt_ = canopen::NmtState::kBootUp;
  bool powered_on_ = false;
  bool silent_ = false;
  std::int64_t next_heartbeat_ns_ = -1;
  std::int64_t master_last_ns_ = -1;
  bool master_lost_ = false;

  // SDO server state
  enum class SdoPhase { kIdle, kUpload, kDownload } sdo_phase_ = SdoPhase::kIdle;
  std::uint16_t sdo_index_ = 0;
  std::uint8_t sdo_sub_ = 0;
  std::vector<std::uint8_t> sdo_buf_;
  std::size_t sdo_pos_ = 0;
  std::size_t sdo_size_ = 0;
  bool sdo_toggle_ = false;
  std::uint64_t sdo_requests_ = 0;

  // PDO
  bool rpdo_pending_[4] = {false, false, false, false};
  can::CanFrame rpdo_frame_[4];
  std::uint64_t rpdos_applied_ = 0, tpdos_sent_ = 0, syncs_ = 0;

  // Drive
  cia402::PowerState power_ = cia402::PowerState::kNotReadyToSwitchOn;
  std::uint16_t last_cw_ = 0;
  bool fault_cause_ = false;
  int ramp_left_ = 0;
  int fault_reaction_left_ = 0;
  std::int8_t mode_ = 0;
  std::int32_t position_ = 0, velocity_ = 0, target_position_ = 0, target_velocity_ = 0;
  std::int16_t torque_ = 0, target_torque_ = 0;
  bool following_error_ = false;
  bool homing_ = false, homed_ = false;
  int homing_left_ = 0;
};

// Several slaves sharing one bus endpoint: pumps the bus into every slave.
class TestSlaveSet {
 public:
  explicit TestSlaveSet(can::Bus& bus) : bus_(bus) {}
  TestSlave& add(TestSlaveOptions options);
  // Receives everything pending and runs every slave's timers; flushes the bus.
  void pump(std::int64_t now_ns);
  TestSlave& at(std::size_t i) { return *slaves_[i]; }
  std::size_t size() const { return slaves_.size(); }

 private:
  can::Bus& bus_;
  std::vector<std::unique_ptr<TestSlave>> slaves_;
};

}  // namespace jointd::test
