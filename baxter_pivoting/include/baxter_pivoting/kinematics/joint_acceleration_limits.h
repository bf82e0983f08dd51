// Rigid-body statics and inertia of an ArmKinematics chain, from the URDF's <inertial> and <limit
// effort>: the joint-space inertia matrix, the gravity torques and, from both, how fast each joint
// can accelerate at a pose. ROS-free; the inertia and gravity torques are ArmDynamics' (arm_dynamics.h).
//
// Why: the stage-1 ramp and the stage-2 stop (paper Eq. 7 assumes an instantaneous stop) are only as
// quick as the joints' accelerations, and those are set by the motors' effort limits against the
// inertia they move (the links beyond the joint, the gripper and the tool) and the gravity torque
// they must hold at the same time.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "baxter_pivoting/kinematics/arm_kinematics.h"

namespace baxter_pivoting {

/// Joint-space inertia matrix M(q) (kg m^2) of the chain's links plus `tip_payload` (a body rigidly
/// held at the tip, expressed in the tip frame; mass 0 for none). Symmetric, dof x dof:
/// ArmDynamics(arm, tip_payload).massMatrix(q).
Eigen::MatrixXd jointSpaceInertia(const ArmKinematics& arm, const Eigen::VectorXd& q,
                                  const RigidBodyInertia& tip_payload);

/// The torques (N m) each joint must exert to hold the arm still at q against `gravity` (m/s^2, in
/// the base frame, e.g. (0, 0, -9.81)).
Eigen::VectorXd gravityTorques(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::Vector3d& gravity,
                               const RigidBodyInertia& tip_payload);

/// One joint's acceleration budget at a pose.
struct JointAccelerationBudget {
  std::string joint;
  double effort = 0.0;          ///< N m, the URDF's effort limit
  double inertia = 0.0;         ///< kg m^2, M_ii: everything beyond the joint, about its axis
  double gravity_torque = 0.0;  ///< N m held against gravity at the pose
  double acceleration = 0.0;    ///< rad/s^2 = (effort - |gravity_torque|) / inertia (>= 0)
};

/// (effort - |gravity torque|) / M_ii for every joint at q: the acceleration one joint can reach
/// alone with the rest of the arm held (the diagonal of M; couplings M_ij are left to the joints'
/// own controllers). A joint whose gravity torque uses up its effort gets 0. Throws
/// std::invalid_argument when a joint has no finite effort limit or no inertia beyond it.
std::vector<JointAccelerationBudget> jointAccelerationLimits(const ArmKinematics& arm, const Eigen::VectorXd& q,
                                                             const Eigen::Vector3d& gravity,
                                                             const RigidBodyInertia& tip_payload);

/// The gripped tool as a body in the tip frame: mass `mass` (kg) at `radius` (m) along the tool's
/// direction `theta` (rad) in the pivot frame (`tip_T_pivot`), with `inertia` (kg m^2) about its
/// centre of mass for rotations about the pivot axis (and about the other axis across the tool).
RigidBodyInertia toolPayload(const Eigen::Isometry3d& tip_T_pivot, double theta, double mass, double radius,
                             double inertia);

}  // namespace baxter_pivoting
