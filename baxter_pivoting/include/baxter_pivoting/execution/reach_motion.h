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
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "baxter_pivoting/execution/pivot_execution.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"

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

/// Why a goal's target pose cannot be used (empty when it can): an empty frame, a non-finite
/// position, a quaternion (x, y, z, w) that is not finite or not of unit length within 1e-3, a
/// reach mode other than 0 (must combine) or 1 (may fall back).
std::string targetPoseProblem(const std::string& frame_id, const Eigen::Vector3d& position,
                              const Eigen::Vector4d& quaternion_xyzw, unsigned reach_mode);

}  // namespace baxter_pivoting
