// Pivoting while reaching, without ROS: the arm carries the gripped tool from where it is to a
// target gripper pose, and the last part of that motion is stage 1 of the pivot, so the tool
// arrives at its angle as the gripper arrives at its pose.
//
// The motion has two segments:
//  - the approach: a smooth joint move (JointMove) from the current joints, at rest,
//    to a via point, at accelerations that keep the tool gripped;
//  - the final segment: stage 1 as the executor drives it (stage1JointVelocities: the ramp, the
//    cruise), from the via point to the joints where the stop command goes out. The arm then
//    stops at its joint accelerations and comes to rest at the target pose.
// The two overlap where the limits allow (ReachPlan::blend_time): stage 1's ramp starts while the
// approach still decelerates into the via point, so the arm does not stop between them.
// The via point is found by integrating stage 1 backwards in time from the stop point, so the
// approach direction is the one stage 1 needs there; the stop point lies short of the target by
// what each joint travels while it decelerates. Every limit is checked on the model (checkStage1
// for the final segment and the stop), and an infeasible reach names the limit that binds.
//
// The pose IK is kinematics/pose_ik.h, the grip torque along the approach grip_torque.h, the check of
// a goal's target pose target_pose.h, and what runs when stage 1 cannot end the reach
// reach_fallback.h.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "baxter_pivoting/execution/joint_move.h"
#include "baxter_pivoting/execution/stage1_profile.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/pose_ik.h"
#include "baxter_pivoting/kinematics/stage1_law.h"

namespace baxter_pivoting {

/// The approach's limits: the tool is held by friction only, so the joint move is gentle.
struct ReachSettings {
  double max_velocity = 0.6;      ///< rad/s per joint during the approach
  /// rad/s per joint instead, when not empty (one per joint).
  std::vector<double> joint_velocities;
  /// The approach's velocity limit of each of `dof` joints (throws std::invalid_argument when
  /// joint_velocities has another size or a value that is not > 0).
  std::vector<double> velocities(int dof) const;
  double max_acceleration = 1.5;  ///< rad/s^2 per joint during the approach
  double max_duration = 15.0;     ///< s the approach may take
  /// The approach need not stop at the via point: its last part may overlap stage 1's ramp, the two
  /// joint velocities added, for up to this fraction (0 .. 1) of the ramp. The plan takes the largest
  /// overlap (to 1/32 of that) that keeps the grip torque, the joints' stage-1 accelerations, their
  /// velocities and ranges within their limits (ReachPlan::blend_time); 0: the arm stops at the via point.
  double max_blend = 1.0;
  /// m/s^2 in the base frame: the held tool's weight, part of the torque the grip must pass to it.
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  IkSettings ik;
  /// Further IK seeds besides the current joints (e.g. the start pose): of the configurations
  /// found at the pose, the reach takes the feasible one with the shortest reach.
  std::vector<Eigen::VectorXd> ik_seeds;
};

/// What makes a reach infeasible.
enum class ReachLimit {
  kNone,               ///< feasible
  kUnreachable,        ///< no joint configuration has the gripper at the pose (IK: the joints named bind)
  kJointPosition,      ///< the via point, or the final segment or its stop, leaves a joint's range
  kJointVelocity,      ///< stage 1 at the target needs a joint faster than its limit
  kJointAcceleration,  ///< the stop would take longer than the joints' accelerations allow (max_stop_time)
  kTravel,             ///< stage 1 would travel farther than max_distance
  kTracking,           ///< stage 1 would deliver theta_dot_0 off by more than max_tracking_error
  kDuration,           ///< the approach would take longer than max_duration
  kGripTorque,         ///< the tool's weight alone needs more torque than the grip passes (max_grip_torque)
};
std::string toString(ReachLimit limit);

struct ReachPlan {
  bool feasible = false;
  ReachLimit limit = ReachLimit::kNone;
  int joint = -1;              ///< the binding joint, -1 when none is singled out
  std::string reason;          ///< names the limit and the joint (empty when feasible)
  Eigen::VectorXd start;       ///< rad, the joints the approach starts from
  Eigen::VectorXd target;      ///< rad, at the target pose (where the arm comes to rest)
  Eigen::VectorXd stop;        ///< rad, where the stop command goes out
  Eigen::VectorXd via;         ///< rad, where the final segment (stage 1) starts, at rest
  Eigen::VectorXd end_velocity;  ///< rad/s at the stop command: stage 1's
  Stage1Profile final_segment;   ///< its ramp and cruise (the executor drives stage 1 with them)
  double stop_time = 0.0;        ///< s the stop takes at the joint accelerations
  double approach_duration = 0.0;  ///< s of the joint move to the via point
  /// rad/s per joint and rad/s^2 the approach's JointMove is built with (the executor streams the same move):
  /// the settings' limits, lowered where the gripped tool would need more torque than
  /// stage1.max_grip_torque (the approach is then slower, never the tool loose).
  std::vector<double> approach_velocities;  ///< per joint
  double approach_acceleration = 0.0;
  double approach_grip_torque = 0.0;  ///< N m, the largest the grip passes to the tool during the approach
  /// s of the approach's end that overlap the final segment (at most its ramp): stage 1 starts this
  /// long before the approach arrives at the via point, from where the approach is then, and the
  /// approach's velocity (reachApproach(plan).velocityAt) adds to stage 1's until it ends. The via
  /// point is chosen so that the blended segment still ends at `stop`. 0: the approach stops at the
  /// via point and stage 1 starts there at rest.
  double blend_time = 0.0;
  PoseError ik_error;            ///< of the target joints from the target pose
  double duration() const { return approach_duration - blend_time + final_segment.stopTime(); }
};

/// The approach of a planned reach: the joint move from `start` to `via` at the plan's velocities and
/// acceleration (throws std::invalid_argument on a plan without one).
JointMove reachApproach(const ReachPlan& plan);

/// The reach from `current` (at rest) to the gripper pose `base_T_tip` whose final segment is
/// stage 1 for `theta_dot0` (rad/s, sign = direction) with the tool at `theta` (rad), by `setup`'s
/// law and limits (its start_pose is ignored; its cruise time is the final segment's).
/// Throws std::invalid_argument on bad input (sizes, non-finite numbers, bad settings).
ReachPlan planReach(const ArmKinematics& arm, const Eigen::VectorXd& current, const Eigen::Isometry3d& base_T_tip,
                    const Stage1Setup& setup, double theta, double theta_dot0, const ReachSettings& settings);

/// One instant of a planned reach.
struct ReachSample {
  double t = 0.0;  ///< s from the start of the approach
  Eigen::VectorXd position, velocity;
  bool final_segment = false;  ///< stage 1 (else the approach)
};
/// The whole reach on the model, every `time_step` s: the approach (the joint move at `settings`'
/// limits, as planned) up to blend_time before its end, then stage 1 integrated forwards as the
/// executor drives it (with the approach's velocity added during the blend), up to the stop command.
std::vector<ReachSample> sampleReach(const ArmKinematics& arm, const ReachPlan& plan, const Stage1Setup& setup,
                                     const ReachSettings& settings, double theta, double theta_dot0, double time_step);

}  // namespace baxter_pivoting
