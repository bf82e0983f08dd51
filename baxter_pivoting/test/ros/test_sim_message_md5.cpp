// The Baxter-compatible messages must carry the robot's md5sums (SDK 1.2), or they do not connect
// to a real Baxter's topics (shared/reference/baxter_interface.md §1).
#include <gtest/gtest.h>
#include <ros/message_traits.h>

#include <string>

#include "baxter_core_msgs/AssemblyState.h"
#include "baxter_core_msgs/DigitalIOState.h"
#include "baxter_core_msgs/EndEffectorCommand.h"
#include "baxter_core_msgs/EndEffectorProperties.h"
#include "baxter_core_msgs/EndEffectorState.h"
#include "baxter_core_msgs/EndpointState.h"
#include "baxter_core_msgs/JointCommand.h"

template <typename M>
std::string md5() {
  return ros::message_traits::MD5Sum<M>::value();
}

TEST(BaxterMessages, Md5sumsEqualTheRobots) {
  EXPECT_EQ(md5<baxter_core_msgs::JointCommand>(), "19bfec8434dd568ab3c633d187c36f2e");
  EXPECT_EQ(md5<baxter_core_msgs::EndpointState>(), "44bea01d596ff699fa1447bec34167ac");
  EXPECT_EQ(md5<baxter_core_msgs::EndEffectorCommand>(), "c003234e90416f2ca02ac7837c42cbb7");
  EXPECT_EQ(md5<baxter_core_msgs::EndEffectorState>(), "ade777f069d738595bc19e246b8ec7a0");
  EXPECT_EQ(md5<baxter_core_msgs::EndEffectorProperties>(), "21b83773ab9a35216d11e427573c76cc");
  EXPECT_EQ(md5<baxter_core_msgs::AssemblyState>(), "356d9dd237ce73b2667da9235f541933");
  EXPECT_EQ(md5<baxter_core_msgs::DigitalIOState>(), "29d0be3859dae81a66b28f167ecec98c");
}

TEST(BaxterMessages, ConstantsHaveTheRobotsValues) {
  EXPECT_EQ(baxter_core_msgs::JointCommand::POSITION_MODE, 1);
  EXPECT_EQ(baxter_core_msgs::JointCommand::VELOCITY_MODE, 2);
  EXPECT_EQ(baxter_core_msgs::EndEffectorProperties::ELECTRIC_GRIPPER, 2);
  EXPECT_EQ(std::string(baxter_core_msgs::EndEffectorCommand::CMD_GO), "go");
  EXPECT_EQ(std::string(baxter_core_msgs::EndEffectorCommand::CMD_CALIBRATE), "calibrate");
}
