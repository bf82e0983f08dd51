// Shared set-ups of the reach's tests (pose IK, reach motion, grip torque, fallbacks): Baxter's left
// arm with the executor's start pose and config/robot.yaml's stage-1 law (eq7) and limits.
#pragma once

#include <Eigen/Geometry>

#include <vector>

#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/stage1_law.h"
#include "baxter_pivoting/testing/baxter_arm.h"

namespace baxter_pivoting {
namespace reach_test {

// config/executor.yaml reset/*: 0.6 rad/s for every joint (the wrist's too).
const std::vector<double> kResetVelocities(7, 0.6);
const std::vector<double> kJointAccelerations = {20.0, 60.0, 30.0, 50.0, 450.0, 245.0, 450.0};

inline const ArmKinematics& arm() {
  static const ArmKinematics a =
      ArmKinematics::fromUrdf(baxter_pivoting::testing::baxterUrdf(), "base", "left_gripper");
  return a;
}

/// config/robot.yaml envelope/*: law eq7 and its limits, the paper tool.
inline Stage1Setup eq7Setup() {
  Stage1Setup s = baxter_pivoting::testing::executorStage1Setup(0.084, kJointAccelerations);
  s.stage1.law = Stage1Law::kEq7;
  s.stage1.max_grip_torque = 0.028;
  s.stage1.max_stop_time = 0.05;
  return s;
}

/// The start pose's gripper moved by `offset` (m, base frame) and turned `yaw` rad about the
/// vertical through the gripper.
inline Eigen::Isometry3d movedGripper(const Eigen::Vector3d& offset, double yaw) {
  Eigen::Isometry3d t = arm().forward(baxter_pivoting::testing::executorStartPose());
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * t.linear();
  t.translation() += offset;
  return t;
}

inline const Eigen::Vector3d kAway(-0.1, 0.2, 0.2);  // 0.3 m from the start pose
constexpr double kTheta = 0.0;
constexpr double kThetaDot0 = 8.0;

}  // namespace reach_test
}  // namespace baxter_pivoting
