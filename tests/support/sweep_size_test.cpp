#include "tests/support/sweep_size.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace jointd::test {
namespace {

constexpr const char* kVariable = "JOINTD_SWEEP_SIZE_TEST";

TEST(SweepSize, UnsetGivesTheDefault) {
  unsetenv(kVariable);
  EXPECT_EQ(sweep_size(kVariable, 123), 123);
}

TEST(SweepSize, APositiveNumberIsTaken) {
  setenv(kVariable, "250000", 1);
  EXPECT_EQ(sweep_size(kVariable, 123), 250000);
  unsetenv(kVariable);
}

TEST(SweepSize, ZeroOrUnparsableFailsInsteadOfSweepingNothing) {
  for (const char* bad : {"0", "-5", "", "abc", "12x", "1e5", "99999999999999999999"}) {
    SCOPED_TRACE(std::string("value \"") + bad + "\"");
    setenv(kVariable, bad, 1);
    EXPECT_NONFATAL_FAILURE(EXPECT_EQ(sweep_size(kVariable, 123), 0), "not a positive whole");
  }
  unsetenv(kVariable);
}

}  // namespace
}  // namespace jointd::test
