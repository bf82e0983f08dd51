// The Baxter-compatible messages must carry the robot's md5sums (SDK 1.2), or they do not connect
// to a real Baxter's topics (shared/reference/baxter_interface.md §1).
#include <gtest/gtest.h>
#include <ros/message_traits.h>

#include <string>

#include "baxter_pivoting/AssemblyState.h"
#include "baxter_pivoting/EndEffectorCommand.h"
#include "baxter_pivoting/EndEffectorProperties.h"
#include "baxter_pivoting/EndEffectorState.h"
#include "baxter_pivoting/EndpointState.h"
#include "baxter_pivoting/JointCommand.h"

template <typename M>
std::string md5() {
  return ros::message_traits::MD5Sum<M>::value();
}

TEST(BaxterMessages, Md5sumsEqualTheRobots) {
  EXPECT_EQ(md5<baxter_pivoting::JointCommand>(), "19bfec8434dd568ab3c633d187c36f2e");
  EXPECT_EQ(md5<baxter_pivoting::EndpointState>(), "44bea01d596ff699fa1447bec34167ac");
  EXPECT_EQ(md5<baxter_pivoting::EndEffectorCommand>(), "c003234e90416f2ca02ac7837c42cbb7");
  EXPECT_EQ(md5<baxter_pivoting::EndEffectorState>(), "ade777f069d738595bc19e246b8ec7a0");
  EXPECT_EQ(md5<baxter_pivoting::EndEffectorProperties>(), "21b83773ab9a35216d11e427573c76cc");
  EXPECT_EQ(md5<baxter_pivoting::AssemblyState>(), "356d9dd237ce73b2667da9235f541933");
}

TEST(BaxterMessages, ConstantsHaveTheRobotsValues) {
  EXPECT_EQ(baxter_pivoting::JointCommand::POSITION_MODE, 1);
  EXPECT_EQ(baxter_pivoting::JointCommand::VELOCITY_MODE, 2);
  EXPECT_EQ(baxter_pivoting::EndEffectorProperties::ELECTRIC_GRIPPER, 2);
  EXPECT_EQ(std::string(baxter_pivoting::EndEffectorCommand::CMD_GO), "go");
  EXPECT_EQ(std::string(baxter_pivoting::EndEffectorCommand::CMD_CALIBRATE), "calibrate");
}
