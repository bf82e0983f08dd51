// The Baxter-compatible messages and services must carry the robot's md5sums (SDK 1.2), or they do
// not connect to a real Baxter's topics and services, and a workspace with Rethink's own
// baxter_core_msgs would see two different types of one name (shared/reference/baxter_interface.md
// §1). Every one of SDK 1.2's 25 messages and 4 services is listed.
#include <gtest/gtest.h>
#include <ros/message_traits.h>
#include <ros/service_traits.h>

#include <string>

#include "baxter_core_msgs/AnalogIOState.h"
#include "baxter_core_msgs/AnalogIOStates.h"
#include "baxter_core_msgs/AnalogOutputCommand.h"
#include "baxter_core_msgs/AssemblyState.h"
#include "baxter_core_msgs/AssemblyStates.h"
#include "baxter_core_msgs/CameraControl.h"
#include "baxter_core_msgs/CameraSettings.h"
#include "baxter_core_msgs/CollisionAvoidanceState.h"
#include "baxter_core_msgs/CollisionDetectionState.h"
#include "baxter_core_msgs/DigitalIOState.h"
#include "baxter_core_msgs/DigitalIOStates.h"
#include "baxter_core_msgs/DigitalOutputCommand.h"
#include "baxter_core_msgs/EndEffectorCommand.h"
#include "baxter_core_msgs/EndEffectorProperties.h"
#include "baxter_core_msgs/EndEffectorState.h"
#include "baxter_core_msgs/EndpointState.h"
#include "baxter_core_msgs/EndpointStates.h"
#include "baxter_core_msgs/HeadPanCommand.h"
#include "baxter_core_msgs/HeadState.h"
#include "baxter_core_msgs/JointCommand.h"
#include "baxter_core_msgs/NavigatorState.h"
#include "baxter_core_msgs/NavigatorStates.h"
#include "baxter_core_msgs/RobustControllerStatus.h"
#include "baxter_core_msgs/SEAJointState.h"
#include "baxter_core_msgs/URDFConfiguration.h"
#include "baxter_core_msgs/CloseCamera.h"
#include "baxter_core_msgs/ListCameras.h"
#include "baxter_core_msgs/OpenCamera.h"
#include "baxter_core_msgs/SolvePositionIK.h"

template <typename M>
std::string md5() {
  return ros::message_traits::MD5Sum<M>::value();
}

template <typename S>
std::string srvMd5() {
  return ros::service_traits::MD5Sum<S>::value();
}

TEST(BaxterMessages, Md5sumsEqualTheRobots) {
  EXPECT_EQ(md5<baxter_core_msgs::AnalogIOState>(), "39af371963dc9e4447e91f430c720b33");
  EXPECT_EQ(md5<baxter_core_msgs::AnalogIOStates>(), "0a05ba3bbb53a8a3b164e34946d619f7");
  EXPECT_EQ(md5<baxter_core_msgs::AnalogOutputCommand>(), "a7b945129a083ca4095d48aa94841d85");
  EXPECT_EQ(md5<baxter_core_msgs::AssemblyState>(), "356d9dd237ce73b2667da9235f541933");
  EXPECT_EQ(md5<baxter_core_msgs::AssemblyStates>(), "63427318d41dbd2077c105027ad82a2b");
  EXPECT_EQ(md5<baxter_core_msgs::CameraControl>(), "01e38dd67dfb36af457f0915248629d1");
  EXPECT_EQ(md5<baxter_core_msgs::CameraSettings>(), "d133bef4a3bd9a6e490a5dc91d20f429");
  EXPECT_EQ(md5<baxter_core_msgs::CollisionAvoidanceState>(), "30f5cb8ae019f1ffe8b599e6d2e589c7");
  EXPECT_EQ(md5<baxter_core_msgs::CollisionDetectionState>(), "7bde38c182b4d08fdc0635b116f65d04");
  EXPECT_EQ(md5<baxter_core_msgs::DigitalIOState>(), "29d0be3859dae81a66b28f167ecec98c");
  EXPECT_EQ(md5<baxter_core_msgs::DigitalIOStates>(), "d434210c6ec20947fec667d6c13d6062");
  EXPECT_EQ(md5<baxter_core_msgs::DigitalOutputCommand>(), "23f05028c1a699fb83e22401228c3a9e");
  EXPECT_EQ(md5<baxter_core_msgs::EndEffectorCommand>(), "c003234e90416f2ca02ac7837c42cbb7");
  EXPECT_EQ(md5<baxter_core_msgs::EndEffectorProperties>(), "21b83773ab9a35216d11e427573c76cc");
  EXPECT_EQ(md5<baxter_core_msgs::EndEffectorState>(), "ade777f069d738595bc19e246b8ec7a0");
  EXPECT_EQ(md5<baxter_core_msgs::EndpointState>(), "44bea01d596ff699fa1447bec34167ac");
  EXPECT_EQ(md5<baxter_core_msgs::EndpointStates>(), "a0ca50a066809a5f065f39f37aa028fb");
  EXPECT_EQ(md5<baxter_core_msgs::HeadPanCommand>(), "23b8a3f4b7ee9de7099d029e57660a8c");
  EXPECT_EQ(md5<baxter_core_msgs::HeadState>(), "71c43b264307205358e7e49be5601348");
  EXPECT_EQ(md5<baxter_core_msgs::JointCommand>(), "19bfec8434dd568ab3c633d187c36f2e");
  EXPECT_EQ(md5<baxter_core_msgs::NavigatorState>(), "680d121a1f16a32647298b292492fffd");
  EXPECT_EQ(md5<baxter_core_msgs::NavigatorStates>(), "2c2eeb02fbbaa6f1ab6c680887f2db78");
  EXPECT_EQ(md5<baxter_core_msgs::RobustControllerStatus>(), "2f15441b7285d915e7e59d3618e173f2");
  EXPECT_EQ(md5<baxter_core_msgs::SEAJointState>(), "d36406dcbb6d860b1b39c4e28f81352b");
  EXPECT_EQ(md5<baxter_core_msgs::URDFConfiguration>(), "0c7028d878027820eed2aa0cbf1f5e4a");
}

TEST(BaxterMessages, ServiceMd5sumsEqualTheRobots) {
  EXPECT_EQ(srvMd5<baxter_core_msgs::CloseCamera>(), "1067b4a7f008fe1ff4bd9668312773fd");
  EXPECT_EQ(srvMd5<baxter_core_msgs::ListCameras>(), "855b31192ab61744e7deb992d94db7ff");
  EXPECT_EQ(srvMd5<baxter_core_msgs::OpenCamera>(), "73eacff63d5f9cca2d986614515a5c8c");
  EXPECT_EQ(srvMd5<baxter_core_msgs::SolvePositionIK>(), "18cc92fd96853eb10b34de0b5c7d3cba");
}

TEST(BaxterMessages, ConstantsHaveTheRobotsValues) {
  EXPECT_EQ(baxter_core_msgs::JointCommand::POSITION_MODE, 1);
  EXPECT_EQ(baxter_core_msgs::JointCommand::VELOCITY_MODE, 2);
  EXPECT_EQ(baxter_core_msgs::JointCommand::TORQUE_MODE, 3);
  EXPECT_EQ(baxter_core_msgs::JointCommand::RAW_POSITION_MODE, 4);
  EXPECT_EQ(baxter_core_msgs::EndEffectorProperties::ELECTRIC_GRIPPER, 2);
  EXPECT_EQ(std::string(baxter_core_msgs::EndEffectorCommand::CMD_GO), "go");
  EXPECT_EQ(std::string(baxter_core_msgs::EndEffectorCommand::CMD_CALIBRATE), "calibrate");
  EXPECT_EQ(baxter_core_msgs::SolvePositionIK::Request::SEED_AUTO, 0);
  EXPECT_EQ(baxter_core_msgs::SolvePositionIK::Request::SEED_USER, 1);
  EXPECT_EQ(baxter_core_msgs::SolvePositionIK::Request::SEED_CURRENT, 2);
  EXPECT_EQ(baxter_core_msgs::SolvePositionIK::Request::SEED_NS_MAP, 3);
  EXPECT_EQ(baxter_core_msgs::SolvePositionIK::Response::RESULT_INVALID, 0);
  EXPECT_EQ(baxter_core_msgs::HeadPanCommand::REQUEST_PAN_VOID, 2);
  EXPECT_EQ(baxter_core_msgs::DigitalIOState::PRESSED, 1);
}
