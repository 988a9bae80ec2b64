// The refusal's sentence names the point, its position and the joint.
#include "control/cartesian/result.hpp"

#include <gtest/gtest.h>

#include <string>

namespace jointd::control::cartesian {
namespace {

TEST(CartesianResult, SentencesNameThePointAndTheJoint) {
  char buf[224];
  Refusal r;
  r.result = Result::kJointLimit;
  r.point = 11;
  r.points = 64;
  r.position = {0.612, 0.0, 0.3};
  r.joint = 0;
  const char* names[] = {"j1", "j2"};
  EXPECT_EQ(std::string(describe(r, names, 2, buf, sizeof buf)),
            "joint 1 (j1) leaves its range at point 12 of 64 on the path, (0.612, 0, 0.3) m");
  r.result = Result::kUnreachable;
  r.point = 63;
  EXPECT_EQ(std::string(describe(r, names, 2, buf, sizeof buf)),
            "the end pose (0.612, 0, 0.3) m is out of reach");
  r.result = Result::kSingularity;
  r.point = 20;
  EXPECT_NE(std::string(describe(r, nullptr, 2, buf, sizeof buf)).find("base axis singularity"),
            std::string::npos);
  EXPECT_STREQ(to_string(Result::kBranchChange), "branch_change");
}

}  // namespace
}  // namespace jointd::control::cartesian
