// What stage 1's check (stage1_check.cpp) shares with its law (stage1_law.cpp): the pivot frame's
// Jacobian, the law before any limit, and the uniform scale the limits allow. Private to the core.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/stage1_law.h"

namespace baxter_pivoting {
namespace stage1_law_detail {

/// The pivot frame's twist per joint velocity, both halves in the pivot frame (rows v_x v_y v_z
/// w_x w_y w_z).
Eigen::Matrix<double, 6, Eigen::Dynamic> pivotJacobian(const ArmKinematics& arm, const Eigen::VectorXd& q,
                                                       const Eigen::Isometry3d& tip_T_pivot);

/// One uniform factor so that no joint passes its velocity limit, nor reaches a position limit
/// within `horizon` s (the same rule as ArmKinematics::twistToJointVelocities).
double limitScale(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double horizon);

/// Unlimited joint velocities for the full theta_dot_0 (or a ramp fraction of it).
Eigen::VectorXd rawJointVelocities(const ArmKinematics& arm, const Eigen::VectorXd& q, const Stage1Setup& setup,
                                   double theta, double theta_dot0, double ramp_scale);

}  // namespace stage1_law_detail
}  // namespace baxter_pivoting
