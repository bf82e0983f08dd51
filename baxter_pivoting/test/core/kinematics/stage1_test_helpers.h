// Shared set-ups of the stage-1 and envelope tests: a one-joint arm whose answer is known in closed
// form, and Baxter's executor stage 1 (config/executor.yaml, config/robot.yaml).
#pragma once

#include <string>

#include "baxter_pivoting/kinematics/stage1_law.h"
#include "baxter_pivoting/testing/baxter_arm.h"

namespace baxter_pivoting {
namespace stage1_test {

using baxter_pivoting::testing::baxterUrdf;

// One revolute joint about base z (velocity limit 2 rad/s, position +-`limit`), the tip 0.4 m
// along the link's x: the pivot frame is the tip frame, so the tool at theta = 0 points along the
// lever and a pure joint rotation is exactly a stage-1 motion with rotation fraction r / (L + r).
inline std::string lever(double upper) {
  return R"(<?xml version="1.0"?><robot name="lever"><link name="base"/><link name="arm"/><link name="tip"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper=")" + std::to_string(upper) + R"(" velocity="2" effort="10"/></joint>
  <joint name="t" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="0.4 0 0"/></joint></robot>)";
}

constexpr double kLever = 0.4, kRadius = 0.1, kJointSpeed = 2.0;

inline Stage1Setup leverSetup() {
  Stage1Setup s;
  s.start_pose = Eigen::VectorXd::Zero(1);
  s.tool_radius = kRadius;
  s.stage1.rotation_fraction = kRadius / (kLever + kRadius);
  s.stage1.damping = 1e-4;
  s.stage1.joint_accelerations = {50.0};
  return s;
}

// config/executor.yaml's stage 1 with config/robot.yaml's joint acceleration limits.
inline Stage1Setup baxterSetup(double radius) {
  return baxter_pivoting::testing::executorStage1Setup(radius, {20, 60, 30, 50, 450, 245, 450});
}

// The same by config/robot.yaml's envelope law (eq7, the grip-torque ramp).
inline Stage1Setup baxterEq7Setup(double radius) {
  return baxter_pivoting::testing::executorEq7Stage1Setup(radius, {20, 60, 30, 50, 450, 245, 450});
}

}  // namespace stage1_test
}  // namespace baxter_pivoting
