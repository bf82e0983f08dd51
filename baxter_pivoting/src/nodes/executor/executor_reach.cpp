// The executor node's reach (the robot side of pivoting while reaching, see executor_robot.cpp):
// the combined reach whose final segment is stage 1, the approach along its joint move (followed by
// the core's ArmMotions), the
// fallbacks' plans, and the joint-velocity limits of the reach and the return to the start pose.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "executor_ros.h"

namespace baxter_pivoting {

ReachPlan PivotExecutor::planCombinedReach(double angle, const PlanAnswer& action, const Eigen::Isometry3d& target) {
  enterStage(PivotStage::kReaching);
  const Stage1Setup setup = reachStage1Setup(action);
  const ReachSettings reach = reachSettings();
  ReachPlan plan;
  try {
    plan = planReach(kinematics_, joints().position, target, setup, angle, action.initial_velocity, reach);
  } catch (const std::invalid_argument& e) {
    throw SessionAborted{std::string("the reach cannot be planned: ") + e.what()};
  }
  if (!plan.feasible) throw CombineInfeasible{plan.reason};
  ROS_INFO("executor: reach: %.2f s to the via point (%.2f rad/s^2; grip torque up to %.4f N m), stage 1 "
           "%.3f s into the target pose, blended over the last %.3f s of the approach (IK error %.2g m)",
           plan.approach_duration, plan.approach_acceleration, plan.approach_grip_torque,
           plan.final_segment.stopTime(), plan.blend_time, plan.ik_error.position);
  return plan;
}

void PivotExecutor::approach(const ReachPlan& plan) {
  // Velocity mode, so that the arm follows the trajectory closely enough to hand over to stage 1
  // while it still moves (position mode trails it by ~0.1 rad at 0.85 rad/s and comes to rest
  // 0.1-0.3 s after its end). The tool is held by friction only; the trajectory bounds what it
  // feels (planReach checked it). Without a blend the arm settles at the via point first.
  const JointMove move = reachApproach(plan);
  motions_.follow(move, move.duration() - plan.blend_time, plan.via, true, "the reach's via point", poseFeedback());
}

ReachSettings PivotExecutor::reachSettings() const {
  ReachSettings reach;
  reach.max_velocity = settings_.reach_max_velocity;
  reach.joint_velocities = reachVelocities();
  reach.max_acceleration = settings_.reach_max_acceleration;
  reach.max_duration = settings_.timeouts.reset;
  reach.max_blend = settings_.reach_max_blend;
  reach.gravity = Eigen::Vector3d(0.0, 0.0, -settings_.gravity);
  // The start pose as a second IK seed: the configuration found from the current joints is not
  // always the one nearest to them, nor found at all when that search ends at a joint limit.
  reach.ik_seeds = {settings_.start_pose};
  return reach;
}

std::vector<double> PivotExecutor::resetVelocities() const {
  return jointVelocityLimits(settings_.reset_max_velocity, settings_.reset_max_wrist_velocity);
}

std::vector<double> PivotExecutor::reachVelocities() const {
  return jointVelocityLimits(settings_.reach_max_velocity, settings_.reach_max_wrist_velocity);
}

std::vector<double> PivotExecutor::jointVelocityLimits(double arm, double wrist) const {
  // Chain order s0 s1 e0 e1 w0 w1 w2: the wrist's motors are more than twice as fast (URDF 4 rad/s
  // against 1.5).
  std::vector<double> v(static_cast<std::size_t>(kinematics_.dof()), arm);
  for (std::size_t i = 4; i < v.size(); ++i) v[i] = wrist;
  return v;
}

Stage1Setup PivotExecutor::reachStage1Setup(const PlanAnswer& action) {
  return stages_.setupFrom(settings_.start_pose, lookup(settings_.tip_link, settings_.pivot_frame),
                           action.finger_distance);
}

std::pair<FallbackOption, FallbackOption> PivotExecutor::planFallbacks(double angle, const PlanAnswer& action,
                                                                       const Eigen::Isometry3d& target) {
  FallbackOption rtp, ptr;
  const Stage1Setup setup = reachStage1Setup(action);
  const ReachSettings reach = reachSettings();
  const Eigen::VectorXd now = joints().position;
  try {
    rtp = planReachThenPivot(kinematics_, now, target, setup, angle, action.initial_velocity, reach);
    ptr = planPivotThenReach(kinematics_, now, target, setup, angle, action.initial_velocity, resetVelocities(),
                             settings_.reset_max_acceleration, reach);
  } catch (const std::invalid_argument& e) {
    throw SessionAborted{std::string("the fallback cannot be planned: ") + e.what()};
  }
  return {rtp, ptr};
}

}  // namespace baxter_pivoting
