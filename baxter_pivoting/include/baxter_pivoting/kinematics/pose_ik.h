// Pose inverse kinematics without ROS: damped least squares of the tip pose, iterated from a seed and
// kept inside the joint limits. A reach solves its target pose with it (execution/reach_motion.h),
// and so does the simulated Baxter's IK service (position_ik.h).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

#include "baxter_pivoting/kinematics/arm_kinematics.h"

namespace baxter_pivoting {

/// Distance between two poses of the same frame: metres between the origins, radians of the
/// rotation from one orientation to the other.
struct PoseError {
  double position = 0.0;
  double orientation = 0.0;
};
PoseError poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

/// Damped least-squares inverse kinematics of the tip pose, iterated from a seed (the current
/// joints, so the answer is the nearby configuration and the approach stays short).
struct IkSettings {
  double damping = 0.05;             ///< lambda of the damped least squares (m / rad)
  double max_step = 0.2;             ///< rad, largest joint change per iteration (keeps the linearisation valid)
  int max_iterations = 300;
  double position_tolerance = 1e-4;  ///< m
  double orientation_tolerance = 1e-3;  ///< rad
  /// Joints are kept this far (rad) inside their position limits: a target exactly at a limit
  /// would leave the stop no room.
  double limit_margin = 0.01;
};

struct IkSolution {
  bool converged = false;
  Eigen::VectorXd q;       ///< the last iterate (clamped into the limits)
  PoseError error;         ///< of FK(q) from the target
  /// Joints held at a position limit (minus the margin) in the last iterate: when the solution did
  /// not converge, these are why.
  std::vector<int> limited_joints;
};
/// Throws std::invalid_argument on a seed of the wrong size, a non-finite seed or target, bad settings.
IkSolution solvePoseIk(const ArmKinematics& arm, const Eigen::VectorXd& seed, const Eigen::Isometry3d& base_T_tip,
                       const IkSettings& settings);

}  // namespace baxter_pivoting
