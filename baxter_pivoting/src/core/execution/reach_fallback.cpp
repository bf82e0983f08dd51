// The reach's fallbacks: pivot then reach, reach then pivot (see reach_fallback.h).
#include "baxter_pivoting/execution/reach_fallback.h"

#include <algorithm>
#include <cmath>

#include "baxter_pivoting/kinematics/pose_ik.h"
#include "baxter_pivoting/kinematics/stage1_check.h"
#include "baxter_pivoting/util/format.h"
#include "reach_internal.h"

namespace baxter_pivoting {

using namespace reach_internal;

std::string toString(ReachFallback fallback) {
  switch (fallback) {
    case ReachFallback::kNone: return "";
    case ReachFallback::kPivotThenReach: return "pivot then reach";
    case ReachFallback::kReachThenPivot: return "reach then pivot";
  }
  return "";
}

ReachFallback chooseFallback(const FallbackOption& reach_then_pivot, const FallbackOption& pivot_then_reach) {
  if (reach_then_pivot.feasible &&
      (!pivot_then_reach.feasible || reach_then_pivot.motion_time <= pivot_then_reach.motion_time))
    return ReachFallback::kReachThenPivot;
  if (pivot_then_reach.feasible) return ReachFallback::kPivotThenReach;
  return ReachFallback::kNone;
}

namespace {

double moveTime(const Eigen::VectorXd& from, const Eigen::VectorXd& to, const std::vector<double>& velocity,
                double acceleration) {
  return jointMove(from, to, velocity, acceleration).duration();
}

/// Stage 1 from `from` (at rest) as checkStage1 found it, to where the arm comes to rest after the
/// stop, and that check; throws nothing a valid setup would not.
Stage1Check stage1From(const ArmKinematics& arm, const Eigen::VectorXd& from, const Stage1Setup& setup_in,
                       double theta, double theta_dot0, Eigen::VectorXd* rest) {
  Stage1Setup setup = setup_in;
  setup.start_pose = from;
  const Stage1Check check = checkStage1(arm, setup, theta, theta_dot0);
  if (!check.feasible) return check;
  Stage1Profile profile;
  profile.ramp_time = check.ramp_time;
  profile.cruise_time = setup.stage1.cruise_time;
  const Eigen::VectorXd stop =
      integrateStage1(arm, from, setup, theta, theta_dot0, profile, setup.stage1.time_step, 0.0, nullptr);
  double scale = 1.0;
  const Eigen::VectorXd qd = stage1JointVelocities(arm, stop, setup, theta, theta_dot0, 1.0, &scale);
  *rest = restAfterStop(stop, qd, setup.stage1.joint_accelerations);
  return check;
}

/// The configuration at the pose nearest (in the approach's time) to `from` of the IK seeds.
IkSolution nearestIk(const ArmKinematics& arm, const Eigen::VectorXd& from, const Eigen::Isometry3d& base_T_tip,
                     const ReachSettings& settings) {
  IkSolution best = solvePoseIk(arm, from, base_T_tip, settings.ik);
  for (const Eigen::VectorXd& seed : settings.ik_seeds) {
    const IkSolution ik = solvePoseIk(arm, seed, base_T_tip, settings.ik);
    if (!ik.converged) continue;
    if (!best.converged || (ik.q - from).cwiseAbs().maxCoeff() < (best.q - from).cwiseAbs().maxCoeff()) best = ik;
  }
  return best;
}

std::string unreachable(const ArmKinematics& arm, const IkSolution& ik) {
  return toString(ReachLimit::kUnreachable) + ": the closest configuration leaves the gripper " +
         formatShort(ik.error.position) + " m / " + formatShort(ik.error.orientation) + " rad from the pose" +
         (ik.limited_joints.empty() ? std::string() : ", " + jointList(arm, ik.limited_joints) + " at a position limit");
}

void validateFallbackInput(const ArmKinematics& arm, const Eigen::VectorXd& current, double theta, double theta_dot0,
                           const ReachSettings& settings) {
  if (current.size() != arm.dof() || !current.allFinite())
    fail("the current joints must be " + formatNumber(arm.dof()) + " finite values");
  if (!std::isfinite(theta) || !std::isfinite(theta_dot0)) fail("theta and theta_dot_0 must be finite");
  if (!(settings.max_velocity > 0.0) || !(settings.max_acceleration > 0.0) || !(settings.max_duration > 0.0))
    fail("the approach's velocity, acceleration and duration must be > 0");
}

}  // namespace

FallbackOption planReachThenPivot(const ArmKinematics& arm, const Eigen::VectorXd& current,
                                  const Eigen::Isometry3d& base_T_tip, const Stage1Setup& setup, double theta,
                                  double theta_dot0, const ReachSettings& settings) {
  validateFallbackInput(arm, current, theta, theta_dot0, settings);
  setup.stage1.validate(arm.dof());
  FallbackOption out;
  const IkSolution ik = nearestIk(arm, current, base_T_tip, settings);
  if (!ik.converged) {
    out.problem = unreachable(arm, ik);
    return out;
  }
  out.target = ik.q;
  Eigen::VectorXd rest;
  const Stage1Check check = stage1From(arm, ik.q, setup, theta, theta_dot0, &rest);
  if (!check.feasible) {
    out.problem = "stage 1 from the target pose: " + describe(check, arm);
    return out;
  }
  const std::vector<double> v = settings.velocities(arm.dof());
  const double there = moveTime(current, ik.q, v, settings.max_acceleration);
  const double back = moveTime(rest, ik.q, v, settings.max_acceleration);
  if (std::max(there, back) > settings.max_duration) {
    out.problem = toString(ReachLimit::kDuration) + ": the move to the pose would take " + formatShort(std::max(there, back)) +
                  " s, more than " + formatShort(settings.max_duration) + " s";
    return out;
  }
  out.feasible = true;
  out.motion_time = there + back;
  return out;
}

FallbackOption planPivotThenReach(const ArmKinematics& arm, const Eigen::VectorXd& current,
                                  const Eigen::Isometry3d& base_T_tip, const Stage1Setup& setup, double theta,
                                  double theta_dot0, const std::vector<double>& reset_velocities,
                                  double reset_acceleration, const ReachSettings& settings) {
  validateFallbackInput(arm, current, theta, theta_dot0, settings);
  const bool velocities_ok = reset_velocities.size() == static_cast<std::size_t>(arm.dof()) &&
                             std::all_of(reset_velocities.begin(), reset_velocities.end(), [](double v) { return v > 0.0; });
  if (!velocities_ok || !(reset_acceleration > 0.0))
    fail("the reset's velocities (one per joint) and acceleration must be > 0");
  setup.stage1.validate(arm.dof());
  if (setup.start_pose.size() != arm.dof() || !setup.start_pose.allFinite()) fail("the start pose must be finite");
  FallbackOption out;
  Eigen::VectorXd rest;
  const Stage1Check check = stage1From(arm, setup.start_pose, setup, theta, theta_dot0, &rest);
  if (!check.feasible) {
    out.problem = "stage 1 from the start pose: " + describe(check, arm);
    return out;
  }
  // The executor's last move solves the IK from where the arm is then.
  const IkSolution ik = solvePoseIk(arm, rest, base_T_tip, settings.ik);
  if (!ik.converged) {
    out.problem = unreachable(arm, ik);
    return out;
  }
  out.target = ik.q;
  out.feasible = true;
  out.motion_time =
      moveTime(current, setup.start_pose, reset_velocities, reset_acceleration) +
      moveTime(rest, ik.q, settings.velocities(arm.dof()), settings.max_acceleration);
  return out;
}

}  // namespace baxter_pivoting
