// When stage 1 cannot be a reach's final segment (reach_motion.h) and the goal may fall back, without
// ROS: the two orders (pivot then reach, reach then pivot), whether each can run and how long its
// moves take, and the choice between them.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "baxter_pivoting/execution/reach_motion.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/stage1_law.h"

namespace baxter_pivoting {

/// What runs when stage 1 cannot be the reach's final segment and the goal may fall back.
enum class ReachFallback {
  kNone,            ///< neither order can run
  kPivotThenReach,  ///< to the start pose, pivot there (the envelope's pose), then to the target pose
  kReachThenPivot,  ///< to the target pose, pivot there with stage 1 from the pose, then back onto it
};
/// "pivot then reach", "reach then pivot", "" (none): the words the result's `fallback` carries.
std::string toString(ReachFallback fallback);

/// One fallback order: whether it can run, why not, and the seconds of joint moves it needs
/// besides the pivot itself (stage 1 takes the same time either way).
struct FallbackOption {
  bool feasible = false;
  std::string problem;     ///< why it cannot run (empty when it can)
  double motion_time = 0.0;  ///< s
  Eigen::VectorXd target;  ///< rad, the joints at the target pose it ends at
};

/// The order with the shorter moves of those that can run (reach then pivot on a tie: it pivots in
/// the plane the tool ends in, the plane the plan was made for); kNone when neither can.
ReachFallback chooseFallback(const FallbackOption& reach_then_pivot, const FallbackOption& pivot_then_reach);

/// Reach then pivot from `current` (at rest): the joints at the pose (IK as planReach seeds it),
/// stage 1 for `theta_dot0` from there by checkStage1 (its limits name the problem), and the move
/// there plus the move back onto the pose from where stage 1 comes to rest (`settings`' limits).
FallbackOption planReachThenPivot(const ArmKinematics& arm, const Eigen::VectorXd& current,
                                  const Eigen::Isometry3d& base_T_tip, const Stage1Setup& setup, double theta,
                                  double theta_dot0, const ReachSettings& settings);

/// Pivot then reach from `current`: the move to `setup.start_pose` at `reset_velocities` (rad/s,
/// one per joint) / `reset_acceleration`, stage 1 there (checkStage1: the pivot the envelope was computed for), then
/// the move to the pose's joints (IK from where stage 1 comes to rest) at `settings`' limits.
FallbackOption planPivotThenReach(const ArmKinematics& arm, const Eigen::VectorXd& current,
                                  const Eigen::Isometry3d& base_T_tip, const Stage1Setup& setup, double theta,
                                  double theta_dot0, const std::vector<double>& reset_velocities,
                                  double reset_acceleration, const ReachSettings& settings);

}  // namespace baxter_pivoting
