// Baxter's left arm as the executor drives it, shared by the kinematics gtests and the benches (a
// testing helper, like tag_scene.h): the package's URDF, the executor's start pose and the pivot
// frame in the gripper frame, and the stage-1 settings of config/executor.yaml.
#pragma once

#include <Eigen/Geometry>

#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "baxter_pivoting/kinematics/stage1_law.h"

namespace baxter_pivoting {
namespace testing {

/// The text of a file of the package's source folder, e.g. "urdf/baxter_arms.urdf" ("" when unreadable).
inline std::string packageFile(const std::string& relative) {
  const std::string here = __FILE__;
  std::ifstream in(here.substr(0, here.rfind("/include/baxter_pivoting/")) + "/" + relative);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// urdf/baxter_arms.urdf, read once.
inline const std::string& baxterUrdf() {
  static const std::string text = packageFile("urdf/baxter_arms.urdf");
  return text;
}

/// config/executor.yaml start_pose/left, chain order s0 ... w2.
inline Eigen::VectorXd executorStartPose() {
  Eigen::VectorXd q(7);
  q << 0.7138, 0.5059, -1.4892, 1.7169, 0.5119, 0.5462, 0.0;
  return q;
}

/// launch/pivot_frames.launch: 15 mm behind the fingertips, z = finger-closing axis, x = approach.
inline Eigen::Isometry3d baxterTipToPivot() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.0, 0.0, -0.015);
  t.linear() = Eigen::Quaterniond(0.5, -0.5, -0.5, -0.5).toRotationMatrix();
  return t;
}

/// Stage 1 from executorStartPose() for a tool of `tool_radius` (m) with config/executor.yaml's
/// stage1/* and kinematics/* (rotation fraction 0.15, pivot-point limits 8 m/s^2 and 30 rad/s^2,
/// 0.4 m of travel; damping, horizon and cruise time as Stage1Settings' own) and these per-joint
/// acceleration limits (rad/s^2).
inline Stage1Setup executorStage1Setup(double tool_radius, std::vector<double> joint_accelerations) {
  Stage1Setup s;
  s.start_pose = executorStartPose();
  s.tip_T_pivot = baxterTipToPivot();
  s.tool_radius = tool_radius;
  s.stage1.rotation_fraction = 0.15;
  s.stage1.max_linear_acceleration = 8.0;
  s.stage1.max_angular_acceleration = 30.0;
  s.stage1.max_distance = 0.4;
  s.stage1.joint_accelerations = std::move(joint_accelerations);
  return s;
}

/// The same with config/robot.yaml's envelope law: eq7, its ramp set by the joints and the grip
/// torque (0.028 N m) instead of the pivot-point limits.
inline Stage1Setup executorEq7Stage1Setup(double tool_radius, std::vector<double> joint_accelerations) {
  Stage1Setup s = executorStage1Setup(tool_radius, std::move(joint_accelerations));
  s.stage1.law = Stage1Law::kEq7;
  s.stage1.max_linear_acceleration = s.stage1.max_angular_acceleration = std::numeric_limits<double>::infinity();
  s.stage1.max_grip_torque = 0.028;
  return s;
}

}  // namespace testing
}  // namespace baxter_pivoting
