#include "drivers/canopen/sdo_client.hpp"

#include <gtest/gtest.h>

#include <string>

#include "drivers/can/loopback_bus.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "tests/drivers/support/test_slave.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::canopen {
namespace {

constexpr std::int64_t kMs = 1'000'000;

class SdoAgainstSlave : public ::testing::Test {
 protected:
  explicit SdoAgainstSlave(const std::string& hub = "sdo-test")
      : master_(hub), slave_bus_(hub), slaves_(slave_bus_) {
    test::TestSlaveOptions o;
    o.node = 5;
    slave_ = &slaves_.add(o);
    client_.configure(5, SdoTiming{20 * kMs, 1});
    slaves_.pump(now_);  // power on
    drain();
  }
  void drain() {
    can::CanFrame f;
    while (master_.receive(f, now_) == can::BusResult::kOk) client_.on_frame(f, now_);
  }
  // Runs until the transfer finishes (or 1 s virtual), 1 ms steps; returns steps taken.
  int run() {
    int steps = 0;
    for (; steps < 1000 && !client_.finished(); ++steps) {
      can::CanFrame f;
      while (client_.poll(now_, &f)) master_.send(f);
      slaves_.pump(now_);
      drain();
      now_ += kMs;
    }
    can::CanFrame f;
    while (client_.poll(now_, &f)) master_.send(f);  // a final abort, if any
    slaves_.pump(now_);
    return steps;
  }
  std::int64_t now_ = 0;
  can::LoopbackBus master_;
  can::LoopbackBus slave_bus_;
  test::TestSlaveSet slaves_;
  test::TestSlave* slave_;
  SdoClient client_;
};

TEST_F(SdoAgainstSlave, ExpeditedUploadAndDownload) {
  ASSERT_EQ(client_.upload(0x1000, 0, now_), SdoStart::kOk);
  run();
  ASSERT_EQ(client_.state(), SdoState::kDone);
  EXPECT_EQ(client_.data().size(), 4u);
  EXPECT_EQ(client_.data_u32(), 0x00020192u);
  client_.reset();
  const std::uint8_t v[2] = {0x64, 0x00};
  ASSERT_EQ(client_.download(0x1017, 0, v, now_), SdoStart::kOk);
  run();
  ASSERT_EQ(client_.state(), SdoState::kDone);
  EXPECT_EQ(slave_->get_u32(0x1017, 0), 100u);
  client_.reset();
  const std::uint8_t one = 9;
  client_.download(0x6060, 0, {&one, 1}, now_);
  run();
  EXPECT_EQ(client_.state(), SdoState::kDone);
  EXPECT_EQ(slave_->get_u32(0x6060, 0), 9u);
}

TEST_F(SdoAgainstSlave, SegmentedUploadOfDeviceName) {
  ASSERT_EQ(client_.upload(0x1008, 0, now_), SdoStart::kOk);
  run();
  ASSERT_EQ(client_.state(), SdoState::kDone);
  const auto d = client_.data();
  EXPECT_EQ(std::string(d.begin(), d.end()), "jointd test servo");
}

TEST_F(SdoAgainstSlave, SegmentedDownloadThenReadBack) {
  // Five segments; the node holds strings of up to 32 bytes (longer ones it refuses).
  const std::string text = "several segments: 0123456789ABCD";
  ASSERT_EQ(client_.download(
                0x2000, 0, {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, now_),
            SdoStart::kOk);
  run();
  ASSERT_EQ(client_.state(), SdoState::kDone) << std::hex << client_.abort_code();
  const auto stored = slave_->get(0x2000, 0);
  EXPECT_EQ(std::string(stored.begin(), stored.end()), text);
  client_.reset();
  client_.upload(0x2000, 0, now_);
  run();
  ASSERT_EQ(client_.state(), SdoState::kDone);
  EXPECT_EQ(std::string(client_.data().begin(), client_.data().end()), text);
}

TEST_F(SdoAgainstSlave, ServerAbortsCarryTheirCode) {
  client_.upload(0x1234, 0, now_);
  run();
  EXPECT_EQ(client_.state(), SdoState::kAborted);
  EXPECT_EQ(client_.abort_code(), sdo_abort::kNoObject);
  EXPECT_EQ(sdo_abort_text(client_.abort_code()), "object does not exist in the object dictionary");
  client_.reset();
  const std::uint8_t v[4] = {1, 0, 0, 0};
  client_.download(0x1000, 0, v, now_);
  run();
  EXPECT_EQ(client_.state(), SdoState::kAborted);
  EXPECT_EQ(client_.abort_code(), sdo_abort::kReadOnly);
  client_.reset();
  client_.upload(0x1018, 9, now_);
  run();
  EXPECT_EQ(client_.abort_code(), sdo_abort::kNoSubIndex);
  client_.reset();
  const std::uint8_t wide[4] = {1, 2, 3, 4};
  client_.download(0x6060, 0, wide, now_);
  run();
  EXPECT_EQ(client_.abort_code(), sdo_abort::kLengthTooHigh);
}

TEST_F(SdoAgainstSlave, SilentServerTimesOutAfterRetriesAndIsToldSo) {
  slave_->set_silent(true);
  client_.upload(0x1000, 0, now_);
  const int steps = run();
  EXPECT_EQ(client_.state(), SdoState::kFailed);
  EXPECT_EQ(client_.abort_code(), sdo_abort::kTimeout);
  EXPECT_EQ(client_.attempts(), 2) << "first try + 1 retry";
  EXPECT_GE(steps, 40);
  EXPECT_LE(steps, 43) << "2 × 20 ms timeout, 1 ms steps";
}

TEST_F(SdoAgainstSlave, RetryRecoversFromOneLostRequest) {
  slave_->set_silent(true);
  client_.upload(0x1000, 0, now_);
  for (int i = 0; i < 5; ++i) {
    can::CanFrame f;
    while (client_.poll(now_, &f)) master_.send(f);
    slaves_.pump(now_);
    now_ += kMs;
  }
  slave_->set_silent(false);
  run();
  EXPECT_EQ(client_.state(), SdoState::kDone);
  EXPECT_EQ(client_.attempts(), 2);
}

TEST(SdoClient, ProtocolErrorsAbortLocally) {
  SdoClient c(7, SdoTiming{10 * kMs, 0});
  ASSERT_EQ(c.upload(0x1008, 0, 0), SdoStart::kOk);
  can::CanFrame out;
  ASSERT_TRUE(c.poll(0, &out));
  EXPECT_EQ(out.id, 0x607u);
  EXPECT_EQ(out.data[0], 0x40);
  // Server says "segmented, 20 bytes", then sends a segment with the wrong toggle.
  can::CanFrame r = can::make_frame(0x587, {});
  r.len = 8;
  r.data[0] = 0x41;
  r.data[1] = 0x08;
  r.data[2] = 0x10;
  r.data[4] = 20;
  ASSERT_TRUE(c.on_frame(r, 1));
  ASSERT_TRUE(c.poll(1, &out));
  EXPECT_EQ(out.data[0], 0x60);
  r.data[0] = 0x10;  // toggle 1, expected 0
  c.on_frame(r, 2);
  EXPECT_EQ(c.state(), SdoState::kFailed);
  EXPECT_EQ(c.abort_code(), sdo_abort::kToggleNotAlternated);
  ASSERT_TRUE(c.poll(2, &out));
  EXPECT_EQ(out.data[0], 0x80) << "abort sent to the server";
  // Frames from other nodes or of the wrong length are not ours / ignored.
  EXPECT_FALSE(c.on_frame(can::make_frame(0x588, {}), 3));
  SdoClient big(7, {});
  big.upload(0x1008, 0, 0);
  big.poll(0, &out);
  r.data[0] = 0x41;
  r.data[4] = 0xFF;
  r.data[5] = 0xFF;  // 65535 bytes: more than we hold
  big.on_frame(r, 1);
  EXPECT_EQ(big.abort_code(), sdo_abort::kOutOfMemory);
}

TEST(SdoClient, StartRulesAndNoAllocation) {
  SdoClient unconfigured;
  EXPECT_EQ(unconfigured.upload(0x1000, 0, 0), SdoStart::kNotConfigured);
  SdoClient c(1, {});
  EXPECT_EQ(c.download(0x2000, 0, {}, 0), SdoStart::kEmpty);
  std::vector<std::uint8_t> huge(SdoClient::kMaxData + 1);
  EXPECT_EQ(c.download(0x2000, 0, huge, 0), SdoStart::kTooLong);
  EXPECT_EQ(c.upload(0x1000, 0, 0), SdoStart::kOk);
  EXPECT_EQ(c.upload(0x1000, 0, 0), SdoStart::kBusy);
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  can::CanFrame out;
  can::CanFrame r = can::make_frame(0x581, {});
  r.len = 8;
  r.data[0] = 0x43;
  r.data[2] = 0x10;  // 0x1000:0
  test::AllocationCounter count;
  c.poll(0, &out);
  c.on_frame(r, 1);
  const std::size_t allocations = count.count();
  EXPECT_EQ(c.state(), SdoState::kDone);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace jointd::canopen
