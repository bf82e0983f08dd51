// urdfJointNames: the sim reports a finger joint only when the URDF declares it.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/kinematics/urdf_joints.h"

using baxter_pivoting::urdfJointLimits;
using baxter_pivoting::urdfJointNames;

namespace {
std::string readUrdf(const std::string& name) {
  std::string here = __FILE__;
  const std::string root = here.substr(0, here.rfind("/test/core/"));
  std::ifstream in(root + "/urdf/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(UrdfJoints, FingersOnlyWhereTheUrdfHasThem) {
  const auto with = urdfJointNames(readUrdf("baxter_arms.urdf"));
  EXPECT_TRUE(with.count("l_gripper_l_finger_joint"));
  EXPECT_TRUE(with.count("r_gripper_l_finger_joint"));
  EXPECT_TRUE(with.count("left_w2"));
  const auto without = urdfJointNames(readUrdf("baxter_arms_no_fingers.urdf"));
  EXPECT_FALSE(without.count("l_gripper_l_finger_joint"));
  EXPECT_FALSE(without.count("r_gripper_l_finger_joint"));
  EXPECT_TRUE(without.count("right_s0"));
}

TEST(UrdfJoints, UnparsableThrows) {
  EXPECT_THROW(urdfJointNames(""), std::invalid_argument);
  EXPECT_THROW(urdfJointNames("<robot name='x'><joint"), std::invalid_argument);
}

TEST(UrdfJoints, LimitsOfTheHeadAndAnArmJoint) {
  const std::string urdf = readUrdf("baxter_arms.urdf");
  const auto pan = urdfJointLimits(urdf, "head_pan");
  ASSERT_TRUE(pan.has_value());
  EXPECT_DOUBLE_EQ(pan->lower, -1.3963);
  EXPECT_DOUBLE_EQ(pan->upper, 1.3963);
  const auto w1 = urdfJointLimits(urdf, "left_w1");
  ASSERT_TRUE(w1.has_value());
  EXPECT_DOUBLE_EQ(w1->upper, 2.094);
  EXPECT_DOUBLE_EQ(w1->velocity, 4.0);
  EXPECT_FALSE(urdfJointLimits(urdf, "head_nod").has_value()) << "a fixed joint has no limits";
  EXPECT_FALSE(urdfJointLimits(urdf, "no_such_joint").has_value());
  EXPECT_THROW(urdfJointLimits("", "head_pan"), std::invalid_argument);
}
