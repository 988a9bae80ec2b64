// cli/joint_option: --joint by number or by name, and the sentence for anything else.
#include "cli/joint_option.hpp"

#include <gtest/gtest.h>

#include "cli/args.hpp"

namespace jointd::cli {
namespace {

const std::vector<std::string> kNames{"lift", "reach", "wrist"};

std::string refusal(std::string_view text) {
  try {
    joint_index("--joint", text, kNames);
  } catch (const UsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << text << " was taken";
  return "";
}

TEST(JointOption, ANumberFromOneOrAName) {
  EXPECT_EQ(joint_index("--joint", "1", kNames), 0);
  EXPECT_EQ(joint_index("--joint", "3", kNames), 2);
  EXPECT_EQ(joint_index("--joint", "reach", kNames), 1);
}

TEST(JointOption, AnythingElseIsRefusedWithWhatIsTakenAndTheNearestName) {
  EXPECT_EQ(
      refusal("0"),
      "--joint: expected a joint number 1..3 or a joint's name (lift, reach, wrist), got '0'");
  EXPECT_EQ(
      refusal("4"),
      "--joint: expected a joint number 1..3 or a joint's name (lift, reach, wrist), got '4'");
  EXPECT_EQ(
      refusal("2x"),
      "--joint: expected a joint number 1..3 or a joint's name (lift, reach, wrist), got '2x'");
  EXPECT_EQ(refusal("reech"),
            "--joint: expected a joint number 1..3 or a joint's name (lift, reach, wrist), got "
            "'reech' (did you mean 'reach'?)");
  EXPECT_EQ(refusal(""),
            "--joint: expected a joint number 1..3 or a joint's name (lift, reach, wrist), got ''");
}

}  // namespace
}  // namespace jointd::cli
