// Stage 1 on the model, without ROS: the law (stage1_law.h) with its cosine ramp and cruise
// integrated from the start pose, then the stage-2 stop at the joints' acceleration limits; what
// limits it first, and why, for an abort message. The executor checks a pivot with it before it
// starts, a reach plans its stop point with restAfterStop, and the envelope searches on it.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/stage1_law.h"

namespace baxter_pivoting {

/// What limits stage 1 first.
enum class Stage1Limit {
  kNone,           ///< deliverable
  kJointVelocity,  ///< a joint would exceed its URDF velocity limit
  kJointPosition,  ///< a joint would reach a position limit (during stage 1, or in the stop)
  kTravel,         ///< the pivot point would travel more than max_distance
  kTracking,       ///< the delivered theta_dot_0 is off by more than max_tracking_error
  kStopTime,       ///< the stop would take longer than max_stop_time (the binding joint: the slowest)
};
std::string toString(Stage1Limit limit);

struct Stage1Check {
  bool feasible = false;
  Stage1Limit limit = Stage1Limit::kNone;
  int joint = -1;               ///< the binding joint (velocity / position), -1 otherwise
  double ramp_time = 0.0;       ///< s, from the joint / pivot accelerations
  double stop_time = 0.0;       ///< s the stage-2 stop takes at the joint accelerations (0: unlimited)
  double travel = 0.0;          ///< m of pivot-point travel until the stop command
  double min_scale = 1.0;       ///< smallest fraction of the twist the limits allowed
  double delivered = 0.0;       ///< rad/s, theta_dot_0 an instantaneous stop would give at the end
  /// Of `delivered`, at the stop command: the gripper's turn and the pivot point's motion along the
  /// tool (StopProfile's shares; 0 when nothing was delivered).
  double turn_share = 0.0;
  double along_share = 0.0;
  Eigen::VectorXd peak_velocity;  ///< rad/s per joint at the stop command
  Eigen::VectorXd stop_pose;      ///< rad per joint at the stop command
};

/// Why a check failed, for an abort message: e.g. "the velocity limit of left_w1 binds" or "the
/// stop would take 0.045 s (left_s0), more than max_stop_time"; "deliverable" when it passed.
std::string describe(const Stage1Check& check, const ArmKinematics& arm);

/// Where each joint comes to rest from `velocity` at `position` when it decelerates at its limit
/// `accelerations` (rad/s^2; empty: an instantaneous stop): the stage-2 stop checkStage1 checks
/// and a reach plans its stop point with.
Eigen::VectorXd restAfterStop(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity,
                              const std::vector<double>& accelerations);

/// Runs stage 1 for `theta_dot0` (rad/s, sign = direction) with the tool at `theta` on the model:
/// feasible when every instant delivers the full twist and the stop stays inside the joint limits.
/// Throws std::invalid_argument on bad input.
Stage1Check checkStage1(const ArmKinematics& arm, const Stage1Setup& setup, double theta, double theta_dot0);

}  // namespace baxter_pivoting
