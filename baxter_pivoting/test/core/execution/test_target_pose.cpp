// Unit tests for the check of a goal's target pose (target_pose.h).
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/execution/target_pose.h"

#include "reach_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::reach_test;
namespace bt = baxter_pivoting::testing;

TEST(TargetPoseProblem, NamesWhatIsWrongWithThePose) {
  const Eigen::Vector3d p(0.7, 0.3, 0.2);
  const Eigen::Vector4d q(0.0, 0.0, 0.0, 1.0);
  EXPECT_EQ(targetPoseProblem("base", p, q, 0), "");
  EXPECT_EQ(targetPoseProblem("base", p, Eigen::Vector4d(0.0, 0.0, 0.70710678, 0.70710678), 1), "");
  EXPECT_NE(targetPoseProblem("", p, q, 0).find("frame_id"), std::string::npos);
  EXPECT_NE(targetPoseProblem("base", Eigen::Vector3d(std::nan(""), 0, 0), q, 0).find("position"), std::string::npos);
  EXPECT_NE(targetPoseProblem("base", p, Eigen::Vector4d(std::nan(""), 0, 0, 1), 0).find("orientation"),
            std::string::npos);
  EXPECT_NE(targetPoseProblem("base", p, Eigen::Vector4d::Zero(), 0).find("length 0"), std::string::npos);
  EXPECT_NE(targetPoseProblem("base", p, q, 2).find("reach_mode 2"), std::string::npos);
}
