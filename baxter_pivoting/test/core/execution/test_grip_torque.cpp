// Unit tests for the grip torque along a joint move (grip_torque.h) on Baxter's left arm.
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/execution/grip_torque.h"
#include "baxter_pivoting/execution/reach_motion.h"

#include "reach_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::reach_test;
namespace bt = baxter_pivoting::testing;

TEST(ApproachGripTorque, TheMotionsPartFallsWithTheSquareOfTheDurationTheWeightsDoesNot) {
  const Eigen::VectorXd start = bt::executorStartPose();
  Eigen::VectorXd to = start;
  to[1] += 0.3;  // s1 and e1: the gripper swings, so the pivot point accelerates along r_perp
  to[3] -= 0.4;
  const auto v = [](const Eigen::VectorXd& q) { return std::vector<double>(q.data(), q.data() + q.size()); };
  const JointMove fast(v(start), v(to), 10.0, 4.0), slow(v(start), v(to), 10.0, 1.0);  // accelerations bind
  ASSERT_NEAR(slow.duration(), 2.0 * fast.duration(), 1e-9);
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  const GripTorque a = approachGripTorque(arm(), fast, eq7Setup(), 0.3, g);
  const GripTorque b = approachGripTorque(arm(), slow, eq7Setup(), 0.3, g);
  EXPECT_GT(a.motion, 1e-3);
  EXPECT_NEAR(b.motion, a.motion / 4.0, 0.02 * a.motion);
  EXPECT_NEAR(b.weight, a.weight, 1e-12);
  // The tool's weight about a pivot axis that tilts away from the vertical: m g r at most.
  EXPECT_GT(a.weight, 0.0);
  EXPECT_LE(a.weight, eq7Setup().tool_mass * 9.81 * eq7Setup().tool_radius + 1e-12);
  // Without gravity only the motion is left.
  EXPECT_EQ(approachGripTorque(arm(), fast, eq7Setup(), 0.3, Eigen::Vector3d::Zero()).weight, 0.0);
  EXPECT_THROW(approachGripTorque(arm(), fast, eq7Setup(), 0.3, g, 1), std::invalid_argument);
}
