// The CiA 402 object table (issue 15: one table instead of four): unique names and addresses,
// found both ways, and the process-data slots are its rows in order.
#include "drivers/cia402/objects.hpp"

#include <gtest/gtest.h>

#include <iterator>
#include <set>
#include <string>

#include "drivers/canopen/process_data.hpp"

namespace jointd::cia402 {
namespace {

TEST(Cia402Objects, NamesAndAddressesAreUniqueAndFoundBothWays) {
  std::set<std::string> names;
  std::set<std::uint32_t> addresses;
  for (const ProfileObject& o : kObjects) {
    EXPECT_TRUE(names.insert(std::string(o.name)).second) << o.name;
    EXPECT_TRUE(addresses.insert((std::uint32_t{o.index} << 8) | o.sub).second) << o.name;
    EXPECT_EQ(find_object(o.name), &o);
    EXPECT_EQ(find_object(o.index, o.sub), &o);
    EXPECT_TRUE(o.bits == 8 || o.bits == 16 || o.bits == 32) << o.name;
  }
  EXPECT_EQ(find_object("spool_set_point"), nullptr) << "a valve's object, not a drive's";
  EXPECT_EQ(find_object(0x60FE, 2), nullptr) << "the brake's mask is a parameter";
  const ProfileObject* target = find_object("target_position");
  ASSERT_NE(target, nullptr);
  EXPECT_EQ(target->index, 0x607A);
  EXPECT_TRUE(target->master_writes);
  EXPECT_TRUE(target->is_signed);
}

TEST(Cia402Objects, ProcessDataSlotsAreTheRowsInOrder) {
  const canopen::ObjectSlots slots;
  for (std::size_t i = 0; i < std::size(kObjects); ++i)
    EXPECT_EQ(slots.find(kObjects[i].index, kObjects[i].sub), static_cast<int>(i))
        << kObjects[i].name;
  EXPECT_EQ(slots.find(0x6040, 0), canopen::slot::kControlword);
  EXPECT_EQ(slots.find(0x60FE, 1), canopen::slot::kDigitalOutputs);
}

}  // namespace
}  // namespace jointd::cia402
