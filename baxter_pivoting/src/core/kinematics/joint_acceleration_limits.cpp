// Joint-space inertia, gravity torques and acceleration budgets of a chain (see joint_acceleration_limits.h).
#include "baxter_pivoting/kinematics/joint_acceleration_limits.h"

#include "baxter_pivoting/kinematics/arm_dynamics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace baxter_pivoting {

// Both from ArmDynamics' Newton-Euler recursion (the package's one rigid-body dynamics), the payload
// lumped into the last joint's body.
Eigen::MatrixXd jointSpaceInertia(const ArmKinematics& arm, const Eigen::VectorXd& q,
                                  const RigidBodyInertia& tip_payload) {
  return ArmDynamics(arm, tip_payload).massMatrix(q);
}

Eigen::VectorXd gravityTorques(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::Vector3d& gravity,
                               const RigidBodyInertia& tip_payload) {
  if (!gravity.allFinite()) throw std::invalid_argument("gravityTorques: gravity is not finite");
  return ArmDynamics(arm, tip_payload).gravityTorques(q, gravity);
}

std::vector<JointAccelerationBudget> jointAccelerationLimits(const ArmKinematics& arm, const Eigen::VectorXd& q,
                                                             const Eigen::Vector3d& gravity,
                                                             const RigidBodyInertia& tip_payload) {
  const ArmDynamics dynamics(arm, tip_payload);
  const Eigen::MatrixXd m = dynamics.massMatrix(q);
  const Eigen::VectorXd tau = dynamics.gravityTorques(q, gravity);
  std::vector<JointAccelerationBudget> out;
  for (int i = 0; i < arm.dof(); ++i) {
    JointAccelerationBudget b;
    b.joint = arm.jointNames()[static_cast<std::size_t>(i)];
    b.effort = arm.efforts()[static_cast<std::size_t>(i)];
    b.inertia = m(i, i);
    b.gravity_torque = tau[i];
    if (!std::isfinite(b.effort))
      throw std::invalid_argument("jointAccelerationLimits: joint '" + b.joint + "' has no effort limit in the URDF");
    if (!(b.inertia > 0.0))
      throw std::invalid_argument("jointAccelerationLimits: nothing with an <inertial> moves with joint '" + b.joint + "'");
    b.acceleration = std::max(0.0, b.effort - std::abs(b.gravity_torque)) / b.inertia;
    out.push_back(b);
  }
  return out;
}

RigidBodyInertia toolPayload(const Eigen::Isometry3d& tip_T_pivot, double theta, double mass, double radius,
                             double inertia) {
  if (!std::isfinite(theta) || !std::isfinite(mass) || !std::isfinite(radius) || !std::isfinite(inertia) || mass < 0.0 ||
      radius < 0.0 || inertia < 0.0)
    throw std::invalid_argument("toolPayload: theta, mass, radius and inertia must be finite, the last three >= 0");
  RigidBodyInertia tool;  // in the pivot frame: a slender body along (cos theta, sin theta, 0)
  tool.mass = mass;
  tool.com = Eigen::Vector3d(radius * std::cos(theta), radius * std::sin(theta), 0.0);
  const Eigen::Vector3d along(std::cos(theta), std::sin(theta), 0.0);
  // `inertia` about every axis across the tool, none about its length.
  tool.inertia = inertia * (Eigen::Matrix3d::Identity() - along * along.transpose());
  return tool.transformed(tip_T_pivot);
}

}  // namespace baxter_pivoting
