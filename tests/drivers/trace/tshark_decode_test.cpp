// A trace of a boot and 100 cycles, decoded by Wireshark's CANopen dissector (tshark), a decoder
// nobody here wrote: no malformed frames, and NMT, SDO, SYNC, PDO and heartbeat frames present.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "drivers/canopen/boot_sequence.hpp"
#include "drivers/canopen/master.hpp"
#include "drivers/trace/trace_recorder.hpp"
#include "tests/drivers/support/fixtures.hpp"
#include "tests/support/run_command.hpp"

namespace jointd {
namespace {

constexpr std::int64_t kMs = 1'000'000;

using test::run_command;

TEST(TsharkDecode, BootAndHundredCyclesDecodeCleanly) {
  int st = 0;
  run_command("command -v tshark >/dev/null 2>&1", &st);
  if (st != 0) GTEST_SKIP() << "tshark not installed (scripts/deps.sh installs it)";
  const std::string path = std::string(JOINTD_BINARY_DIR) + "/tshark_boot_100_cycles.pcap";
  {
    trace::TraceRecorder rec;
    std::string e;
    trace::TraceOptions o;
    o.pcap_path = path;
    o.time_offset_ns = 1'700'000'000LL * 1'000'000'000LL;
    ASSERT_TRUE(rec.start(o, &e)) << e;
    test::VirtualRig rig("tshark");
    rig.add_slaves(3);
    trace::TracingBus bus(rig.master_bus, rec);
    const canopen::BusConfig cfg = test::cia402_bus("can0", 3);
    canopen::BootSequence seq(cfg);
    rig.run(
        kMs, 2'000 * kMs,
        [&](std::int64_t t) {
          can::CanFrame f;
          while (bus.receive(f, t) == can::BusResult::kOk) seq.on_frame(f, t);
          seq.step(t, bus);
        },
        [&] { return seq.finished(); });
    ASSERT_TRUE(seq.all_ok()) << seq.report_text();
    canopen::Master master(cfg, bus, 0.001);
    std::vector<cia402::Drive> drives(3);
    for (int k = 0; k < 100; ++k) {
      master.process_rx(rig.now);
      for (std::size_t i = 0; i < 3; ++i) {
        cia402::DriveCommand c;
        c.request = cia402::DriveRequest::kOperationEnabled;
        c.position = 0.01 * k;
        drives[i].write(c, master.feedback(i), master.command(i));
      }
      master.send_cycle(rig.now);
      rig.slaves.pump(rig.now);
      rig.now += kMs;
    }
    rig.slaves.at(1).inject_fault(0x2310, rig.now, rig.slave_bus);
    master.process_rx(rig.now);
    rec.stop();
    ASSERT_EQ(rec.dropped(), 0u);
    ASSERT_GT(rec.written(), 900u);
  }
  const std::string out =
      run_command("tshark -r '" + path +
                      "' -d \"can.subdissector,canopen\" -T fields -e _ws.col.Protocol "
                      "-e _ws.col.Info -e _ws.malformed 2>&1",
                  &st);
  ASSERT_EQ(st, 0) << out.substr(0, 2000);
  EXPECT_EQ(out.find("Malformed"), std::string::npos) << out.substr(0, 4000);
  std::map<std::string, int> kinds;
  std::size_t pos = 0;
  int lines = 0;
  while (pos < out.size()) {
    const std::size_t nl = out.find('\n', pos);
    const std::string line =
        out.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? out.size() : nl + 1;
    ++lines;
    for (const char* k : {"NMT:", "NMT Error Control", "SYNC", "PDO", "SDO", "EMCY"})
      if (line.find(k) != std::string::npos) ++kinds[k];
  }
  EXPECT_GT(lines, 900);
  EXPECT_GE(kinds["NMT:"], 6) << out.substr(0, 3000);
  EXPECT_GE(kinds["SYNC"], 100);
  EXPECT_GE(kinds["PDO"], 100 * 3 * 3);
  EXPECT_GE(kinds["SDO"], 50);
  EXPECT_GE(kinds["NMT Error Control"], 10) << "heartbeats (and boot-ups)";
  EXPECT_GE(kinds["EMCY"], 1);
}

}  // namespace
}  // namespace jointd
