// The executor node's reach (the robot side of pivoting while reaching, see executor_robot.cpp):
// the combined reach whose final segment is stage 1, the approach along its joint move, the
// fallbacks' plans, and the joint-velocity limits of the reach and the return to the start pose.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "executor_ros.h"

namespace baxter_pivoting {

ReachPlan PivotExecutor::planCombinedReach(double angle, const PlanAnswer& action, const Eigen::Isometry3d& target) {
  setStage(PivotStage::kReaching);
  // Stage 1 by the envelope's law is what the reach plans with (the fixed twist has no checked
  // model of its own at another pose).
  if (envelope_.empty()) throw CombineInfeasible{"pivoting while reaching needs the velocity envelope (envelope/enabled)"};
  const Stage1Setup setup = reachStage1Setup(action);
  const ReachSettings reach = reachSettings();
  ReachPlan plan;
  try {
    plan = planReach(kinematics_, currentJoints(), target, setup, angle, action.initial_velocity, reach);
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
  followMove(move, move.duration() - plan.blend_time, plan.via, true, "the reach's via point", true);
}

void PivotExecutor::followMove(const JointMove& move, double hand_over, const Eigen::VectorXd& to, bool velocity,
                               const std::string& what, bool pose_feedback) {
  constexpr double kGain = 10.0;          // 1/s; a 10 ms old joint state leaves the loop well damped
  constexpr double kMaxCorrection = 0.2;  // rad/s of pull per joint
  const auto vec = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
  };
  const bool settle = hand_over >= move.duration();
  const ros::WallTime start = ros::WallTime::now();
  ros::Rate rate(velocity ? settings_.command_rate : 100.0);
  double next_feedback = 0.0;
  while (true) {
    checkCancelAndFaults();
    const double t = (ros::WallTime::now() - start).toSec();
    const BaxterArm::JointSnapshot now = arm_.joints();
    const double error = (now.position - to).cwiseAbs().maxCoeff();
    if (pose_feedback && target_ && t >= next_feedback) {
      feedback_.pose_distance = baxter_pivoting::poseError(kinematics_.forward(now.position), *target_).position;
      publishFeedback();
      next_feedback = t + 0.1;
    }
    if (t >= hand_over &&
        (!settle || (error < settings_.start_pose_tolerance && now.velocity.cwiseAbs().maxCoeff() < 0.05)))
      break;
    if (t > settings_.timeouts.reset)
      throw SessionAborted{"the arm did not reach " + what + " within " + fmt(settings_.timeouts.reset) +
                    " s (largest joint error " + fmt(error) + " rad)"};
    // The tool is held by friction only, so the arm must never lunge at a distant target: position
    // mode gets the trajectory's next waypoint (the last is the target itself), velocity mode its
    // velocity and a pull towards it.
    const Eigen::VectorXd q_ref = vec(move.at(std::min(t, move.duration())));
    if (velocity) {
      const Eigen::VectorXd pull = (kGain * (q_ref - now.position)).cwiseMax(-kMaxCorrection).cwiseMin(kMaxCorrection);
      arm_.commandVelocities(vec(move.velocityAt(std::min(t, move.duration()))) + pull);
    } else {
      arm_.commandPositions(q_ref);
    }
    rate.sleep();
  }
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
  Stage1Setup setup = stage1_setup_;
  setup.start_pose = settings_.start_pose;
  setup.tip_T_pivot = lookup(settings_.tip_link, settings_.pivot_frame);
  setup.stage1.cruise_time = stage1CruiseTime(releaseAt(action.finger_distance));
  return setup;
}

std::pair<FallbackOption, FallbackOption> PivotExecutor::planFallbacks(double angle, const PlanAnswer& action,
                                                                       const Eigen::Isometry3d& target) {
  FallbackOption rtp, ptr;
  if (envelope_.empty()) {
    // Stage 1 away from the start pose has no checked model without the envelope's law.
    rtp.problem = "stage 1 away from the start pose needs the velocity envelope";
    ptr.feasible = true;
    return {rtp, ptr};
  }
  const Stage1Setup setup = reachStage1Setup(action);
  const ReachSettings reach = reachSettings();
  const Eigen::VectorXd now = currentJoints();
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
