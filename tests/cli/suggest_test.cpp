#include "cli/suggest.hpp"

#include <gtest/gtest.h>

namespace jointd::cli {
namespace {

TEST(Suggest, FindsCloseNamesOnly) {
  const std::vector<std::string> names = {"--robot", "--terms", "--all-frames", "--sample"};
  EXPECT_EQ(closest_match("--robto", names), "--robot");  // transposition = one edit
  EXPECT_EQ(closest_match("--term", names), "--terms");
  EXPECT_EQ(closest_match("--allframes", names), "--all-frames");
  EXPECT_EQ(closest_match("--xyzzy", names), "");
  EXPECT_EQ(closest_match("--robot", names), "");  // identical is not a suggestion
  EXPECT_EQ(closest_match(std::string(1000, 'x'), names), "");
  EXPECT_EQ(did_you_mean("verison", {"version", "fk"}), " (did you mean 'version'?)");
  EXPECT_EQ(did_you_mean("zz", {"version", "fk"}), "");
}

TEST(Suggest, ListedAsASentenceListsThem) {
  EXPECT_EQ(listed({"lift", "reach", "wrist"}), "lift, reach, wrist");
  EXPECT_EQ(listed({"j1"}), "j1");
  EXPECT_EQ(listed({}), "");
}

}  // namespace
}  // namespace jointd::cli
