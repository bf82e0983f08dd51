// The torque the closed grip passes to the held tool about the pivot axis along a joint motion,
// without ROS: a reach's approach is slowed where it would need more than stage 1 may use
// (reach_motion.h), and its blend into stage 1 is kept within it.
#pragma once

#include <Eigen/Core>

#include "baxter_pivoting/execution/joint_move.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/stage1_law.h"

namespace baxter_pivoting {

/// The largest torque (N m) about the pivot axis that the closed grip passes to the tool at
/// `theta` along a joint move, sampled `samples` times: J alpha + m r (a - g) . r_perp, a and alpha
/// the pivot point's acceleration and the gripper's angular one (setup's tool and tip_T_pivot).
/// `motion` is the part from the arm's accelerations, which scales with 1 / duration^2 when the
/// same path is slowed down; `weight` the part from gravity, which does not.
struct GripTorque {
  double motion = 0.0;
  double weight = 0.0;
};
GripTorque approachGripTorque(const ArmKinematics& arm, const JointMove& move, const Stage1Setup& setup, double theta,
                              const Eigen::Vector3d& gravity, int samples = 100);

/// The same at one instant of a joint motion: the arm at `q` moving at `qd` and accelerating at `qdd`.
GripTorque gripTorqueAt(const ArmKinematics& arm, const Stage1Setup& setup, double theta, const Eigen::Vector3d& gravity,
                        const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

}  // namespace baxter_pivoting
