#include "config/yaml_edit.hpp"

#include <gtest/gtest.h>

namespace jointd::config {
namespace {

const std::string kText =
    "# a robot\n"
    "name: arm   # its name\n"
    "joints:\n"
    "  - name: j1\n"
    "    limits: {min: -160 deg, max: 160 deg, velocity: 2.5, jerk: 50}\n"
    "  - name: j2\n"
    "    limits:\n"
    "      velocity: 3   # rad/s\n"
    "      jerk: 40\n"
    "controller:\n"
    "  pid:\n"
    "    lift: {Pgain: 15, FF1: 3.1}\n"
    "  feedforward: 1\n"
    "\n"
    "# the end\n";

TEST(YamlEdit, ReplacesAScalarInAFlowMapKeepingEverythingElse) {
  const std::string t = apply_yaml_edit(kText, {{"controller", "pid", "lift", "Pgain"}, "20"});
  EXPECT_EQ(t, std::string(kText).replace(kText.find("Pgain: 15"), 9, "Pgain: 20"));
}

TEST(YamlEdit, ReplacesAScalarInABlockMapBeforeItsComment) {
  const std::string t =
      apply_yaml_edit(kText, {{"joints", "[name=j2]", "limits", "velocity"}, "2.25"});
  EXPECT_NE(t.find("      velocity: 2.25   # rad/s\n"), std::string::npos) << t;
  const std::string u =
      apply_yaml_edit(kText, {{"joints", "[name=j1]", "limits", "velocity"}, "2"});
  EXPECT_NE(u.find("{min: -160 deg, max: 160 deg, velocity: 2, jerk: 50}"), std::string::npos)
      << u;
}

TEST(YamlEdit, AddsAMissingKeyToAFlowMapAndToABlockMap) {
  const std::string t = apply_yaml_edit(kText, {{"controller", "pid", "lift", "Igain"}, "0.5"});
  EXPECT_NE(t.find("lift: {Pgain: 15, FF1: 3.1, Igain: 0.5}"), std::string::npos) << t;
  const std::string u = apply_yaml_edit(kText, {{"controller", "speed_override"}, "0.5"});
  EXPECT_NE(u.find("  feedforward: 1\n  speed_override: 0.5\n\n# the end\n"), std::string::npos)
      << u;
  const std::string v = apply_yaml_edit(kText, {{"safety", "following_error"}, "[0.1, 0.2]"});
  EXPECT_NE(v.find("  feedforward: 1\nsafety:\n  following_error: [0.1, 0.2]\n\n# the end\n"),
            std::string::npos)
      << v;
}

TEST(YamlEdit, SaysWhatItCannotWrite) {
  const std::string block = "safety:\n  following_error:\n    - 0.1\n    - 0.2\n";
  try {
    apply_yaml_edit(block, {{"safety", "following_error"}, "[0.1, 0.3]"});
    FAIL() << "a block sequence was rewritten";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("safety.following_error is a block sequence"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(apply_yaml_edit(kText, {{"joints", "[name=j9]", "limits", "jerk"}, "1"}),
               std::runtime_error);
}

}  // namespace
}  // namespace jointd::config
