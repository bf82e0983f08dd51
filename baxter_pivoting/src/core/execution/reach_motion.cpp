// The reach whose final segment is stage 1 (see reach_motion.h): the stop and via points, the
// approach and its blend into stage 1, and the samples of the whole motion.
#include "baxter_pivoting/execution/reach_motion.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "baxter_pivoting/execution/grip_torque.h"
#include "baxter_pivoting/kinematics/stage1_check.h"
#include "baxter_pivoting/util/format.h"
#include "reach_internal.h"

namespace baxter_pivoting {

using namespace reach_internal;

namespace {

/// The via point for a final segment ending at `stop`: stage 1 integrated backwards from it, then
/// corrected by shooting (the forward integration is the one that counts) until it ends there.
Eigen::VectorXd viaFor(const ArmKinematics& arm, const Eigen::VectorXd& stop, const Stage1Setup& setup, double theta,
                       double theta_dot0, const Stage1Profile& profile) {
  const double end = profile.stopTime();
  const int steps = std::max(1, static_cast<int>(std::ceil(end / setup.stage1.time_step)));
  const double dt = end / steps;
  Eigen::VectorXd q = stop;
  for (int k = steps - 1; k >= 0; --k) {
    const double s = profile.scaleAt(k * dt);
    if (s <= 0.0) continue;
    double scale = 1.0;
    q -= stage1JointVelocities(arm, q, setup, theta, theta_dot0, s, &scale) * dt;
  }
  for (int i = 0; i < 5; ++i) {
    const Eigen::VectorXd miss =
        integrateStage1(arm, q, setup, theta, theta_dot0, profile, setup.stage1.time_step, 0.0, nullptr) - stop;
    if (miss.cwiseAbs().maxCoeff() < 1e-7) break;
    q -= miss;
  }
  return q;
}

ReachLimit fromStage1(Stage1Limit l) {
  switch (l) {
    case Stage1Limit::kNone: return ReachLimit::kNone;
    case Stage1Limit::kJointVelocity: return ReachLimit::kJointVelocity;
    case Stage1Limit::kJointPosition: return ReachLimit::kJointPosition;
    case Stage1Limit::kTravel: return ReachLimit::kTravel;
    case Stage1Limit::kTracking: return ReachLimit::kTracking;
    case Stage1Limit::kStopTime: return ReachLimit::kJointAcceleration;
  }
  return ReachLimit::kNone;
}

}  // namespace

std::vector<double> ReachSettings::velocities(int dof) const {
  if (joint_velocities.empty()) return std::vector<double>(static_cast<std::size_t>(dof), max_velocity);
  if (static_cast<int>(joint_velocities.size()) != dof)
    fail(formatNumber(joint_velocities.size()) + " approach velocities for " + formatNumber(dof) + " joints");
  for (double v : joint_velocities)
    if (!(v > 0.0)) fail("the approach's velocities must be > 0");
  return joint_velocities;
}

std::string toString(ReachLimit limit) {
  switch (limit) {
    case ReachLimit::kNone: return "none";
    case ReachLimit::kUnreachable: return "pose unreachable";
    case ReachLimit::kJointPosition: return "joint position limit";
    case ReachLimit::kJointVelocity: return "joint velocity limit";
    case ReachLimit::kJointAcceleration: return "joint acceleration limit";
    case ReachLimit::kTravel: return "stage-1 travel limit";
    case ReachLimit::kTracking: return "stage-1 tracking error";
    case ReachLimit::kDuration: return "approach duration";
    case ReachLimit::kGripTorque: return "grip torque limit";
  }
  return "unknown";
}

namespace {

/// Peaks over a final segment's samples up to `window` s from its start: the grip torque (its
/// motion and weight parts at each instant, summed) and the largest |joint acceleration| over its
/// stage-1 limit (0 without limits).
struct SegmentLoads {
  double grip = 0.0;
  double acceleration = 0.0;
};
SegmentLoads segmentLoads(const ArmKinematics& arm, const Stage1Setup& setup, double theta,
                          const Eigen::Vector3d& gravity, const std::vector<ReachSample>& s, double window) {
  SegmentLoads out;
  const std::vector<double>& acc = setup.stage1.joint_accelerations;
  for (std::size_t k = 1; k < s.size() && s[k].t - s.front().t <= window + 1e-9; ++k) {
    const double dt = s[k].t - s[k - 1].t;
    if (dt <= 0.0) continue;
    const Eigen::VectorXd qdd = (s[k].velocity - s[k - 1].velocity) / dt;
    const GripTorque g = gripTorqueAt(arm, setup, theta, gravity, s[k].position, s[k].velocity, qdd);
    out.grip = std::max(out.grip, g.motion + g.weight);
    for (std::size_t i = 0; i < acc.size() && static_cast<Eigen::Index>(i) < qdd.size(); ++i)
      out.acceleration = std::max(out.acceleration, std::abs(qdd[static_cast<Eigen::Index>(i)]) / acc[i]);
  }
  return out;
}

/// One overlap of a plan's approach and its final segment, as blendApproach tries it.
struct BlendCandidate {
  bool fits = false;
  Eigen::VectorXd via;   ///< shot so that the blended segment ends at the plan's stop
  double blend = 0.0;    ///< s
  double approach_duration = 0.0;
  double approach_grip_torque = 0.0;
};

/// `blend` s of overlap: the via point shot again so that the blended final segment ends at
/// plan.stop, then the checks (blendApproach). `plain` is the unblended segment's samples.
BlendCandidate tryBlend(const ArmKinematics& arm, const Stage1Setup& setup, double theta, double theta_dot0,
                        const ReachSettings& settings, const ReachPlan& plan, const std::vector<ReachSample>& plain,
                        double blend) {
  BlendCandidate c;
  const double dt = setup.stage1.time_step;
  Eigen::VectorXd via = plan.via;
  JointMove approach = jointMove(plan.start, via, plan.approach_velocities, plan.approach_acceleration);
  blend = std::min(blend, approach.duration());
  if (!(blend > 0.0)) return c;
  double miss = 0.0;
  for (int i = 0; i < 8; ++i) {
    approach = jointMove(plan.start, via, plan.approach_velocities, plan.approach_acceleration);
    const Eigen::VectorXd end = integrateStage1(arm, via, setup, theta, theta_dot0, plan.final_segment, dt, 0.0,
                                                nullptr, Carried{&approach, blend});
    miss = (end - plan.stop).cwiseAbs().maxCoeff();
    if (miss < 1e-7) break;
    via -= end - plan.stop;
  }
  if (miss > 1e-5) return c;
  std::vector<ReachSample> blended;
  integrateStage1(arm, via, setup, theta, theta_dot0, plan.final_segment, dt, 0.0, &blended, Carried{&approach, blend});
  const std::vector<JointLimits>& lim = arm.limits();
  for (int i = 0; i < arm.dof(); ++i)
    if (via[i] < lim[static_cast<std::size_t>(i)].lower || via[i] > lim[static_cast<std::size_t>(i)].upper) return c;
  for (const ReachSample& x : blended)
    for (int i = 0; i < arm.dof(); ++i) {
      const JointLimits& l = lim[static_cast<std::size_t>(i)];
      if (x.position[i] < l.lower || x.position[i] > l.upper || std::abs(x.velocity[i]) > l.velocity * (1.0 + 1e-9))
        return c;
    }
  const double max_torque = setup.stage1.max_grip_torque;
  const SegmentLoads with = segmentLoads(arm, setup, theta, settings.gravity, blended, blend + dt);
  const SegmentLoads without = segmentLoads(arm, setup, theta, settings.gravity, plain, blend + dt);
  if (std::isfinite(max_torque) && with.grip > std::max(max_torque, without.grip) + 1e-9) return c;
  if (with.acceleration > std::max(1.0, without.acceleration) + 1e-9) return c;
  const GripTorque torque = approachGripTorque(arm, approach, setup, theta, settings.gravity);
  if (std::isfinite(max_torque) && torque.motion + torque.weight > std::max(max_torque, plan.approach_grip_torque))
    return c;
  c.fits = true;
  c.via = via;
  c.blend = blend;
  c.approach_duration = approach.duration();
  c.approach_grip_torque = torque.motion + torque.weight;
  return c;
}

/// The blend of a feasible plan's approach into its final segment (ReachPlan::blend_time): the
/// largest overlap, up to the ramp times settings.max_blend (found to 1/32 of it by bisection), for
/// which the blended segment, with the via point shot again so that it still ends at plan.stop,
/// stays within the joints' ranges and velocity limits, and within the grip torque and the joints'
/// stage-1 accelerations, or within what stage 1 alone already needs over the overlap. Leaves the
/// plan as it is (no blend) when none fits.
void blendApproach(const ArmKinematics& arm, const Stage1Setup& setup, double theta, double theta_dot0,
                   const ReachSettings& settings, ReachPlan& plan) {
  const double longest = settings.max_blend * plan.final_segment.ramp_time;
  if (!(longest > 0.0)) return;
  std::vector<ReachSample> plain;
  integrateStage1(arm, plan.via, setup, theta, theta_dot0, plan.final_segment, setup.stage1.time_step, 0.0, &plain);
  BlendCandidate best = tryBlend(arm, setup, theta, theta_dot0, settings, plan, plain, longest);
  if (!best.fits) {
    // The loads grow with the overlap (the approach's deceleration meets more of the ramp).
    double fits = 0.0, fails = longest;
    for (int i = 0; i < 5; ++i) {
      const double mid = 0.5 * (fits + fails);
      const BlendCandidate c = tryBlend(arm, setup, theta, theta_dot0, settings, plan, plain, mid);
      if (c.fits) {
        best = c;
        fits = mid;
      } else {
        fails = mid;
      }
    }
  }
  if (!best.fits) return;
  plan.via = best.via;
  plan.blend_time = best.blend;
  plan.approach_duration = best.approach_duration;
  plan.approach_grip_torque = best.approach_grip_torque;
}

/// The joint whose speed in qd is the largest share of its velocity limit (the first of equals).
int mostLimitedJoint(const ArmKinematics& arm, const Eigen::VectorXd& qd) {
  const std::vector<JointLimits>& lim = arm.limits();
  int worst = 0;
  for (int i = 1; i < arm.dof(); ++i)
    if (std::abs(qd[i]) / lim[static_cast<std::size_t>(i)].velocity >
        std::abs(qd[worst]) / lim[static_cast<std::size_t>(worst)].velocity)
      worst = i;
  return worst;
}

/// The first joint of q outside its position range, or -1.
int firstOutsideRange(const ArmKinematics& arm, const Eigen::VectorXd& q) {
  for (int i = 0; i < arm.dof(); ++i) {
    const JointLimits& l = arm.limits()[static_cast<std::size_t>(i)];
    if (q[i] < l.lower || q[i] > l.upper) return i;
  }
  return -1;
}

/// The reach to the joints `ik` found for the pose (planReach's checks, in its order).
ReachPlan planToIkSolution(const ArmKinematics& arm, const Eigen::VectorXd& current, const IkSolution& ik,
                           const Stage1Setup& setup_in, double theta, double theta_dot0, const ReachSettings& settings) {
  ReachPlan plan;
  plan.start = current;
  auto infeasible = [&](ReachLimit limit, int joint, const std::string& why) {
    plan.feasible = false;
    plan.limit = limit;
    plan.joint = joint;
    plan.reason = limit == ReachLimit::kUnreachable
                      ? toString(limit) + ": " + why
                      : toString(limit) + (joint >= 0 ? " of " + arm.jointNames()[static_cast<std::size_t>(joint)] : "") +
                            " binds: " + why;
    return plan;
  };

  // Where the arm comes to rest: the joint configuration at the pose.
  plan.ik_error = ik.error;
  plan.target = ik.q;
  if (!ik.converged) {
    const std::string at = ik.limited_joints.empty()
                               ? "no joint is at a limit (the pose is beyond the arm's reach)"
                               : jointList(arm, ik.limited_joints) + " at a position limit";
    return infeasible(ReachLimit::kUnreachable, ik.limited_joints.empty() ? -1 : ik.limited_joints.front(),
                      "the closest configuration leaves the gripper " + formatShort(ik.error.position) + " m / " +
                          formatShort(ik.error.orientation) + " rad from the pose, " + at);
  }

  // The stop point, short of the target by each joint's travel while it decelerates, and the
  // final segment's ramp at the via point (what the executor's check computes there): a fixed
  // point of both, found in a few rounds since both change little with the via point.
  Stage1Setup setup = setup_in;
  const std::vector<double>& acc = setup.stage1.joint_accelerations;
  plan.stop = plan.target;
  Eigen::VectorXd via = plan.target;
  Stage1Profile profile;
  profile.cruise_time = setup.stage1.cruise_time;
  for (int round = 0; round < 4; ++round) {
    setup.start_pose = via;
    profile.ramp_time = stage1RampTime(arm, setup, theta, theta_dot0);
    double scale = 1.0;
    const Eigen::VectorXd qd = stage1JointVelocities(arm, plan.stop, setup, theta, theta_dot0, 1.0, &scale);
    plan.stop = plan.target - (restAfterStop(plan.target, qd, acc) - plan.target);
    via = viaFor(arm, plan.stop, setup, theta, theta_dot0, profile);
  }
  plan.via = via;
  plan.final_segment = profile;
  double scale = 1.0;
  plan.end_velocity = stage1JointVelocities(arm, plan.stop, setup, theta, theta_dot0, 1.0, &scale);
  const std::vector<JointLimits>& lim = arm.limits();
  // Stage 1's velocity at the stop point first: when it does not fit, the via point found by the
  // scaled-down law is meaningless and would only report a position limit.
  if (scale < setup.stage1.min_twist_scale - 1e-9 && scale > 0.0) {
    const Eigen::VectorXd raw = plan.end_velocity / scale;
    const int worst = mostLimitedJoint(arm, raw);
    if (std::abs(raw[worst]) > lim[static_cast<std::size_t>(worst)].velocity)
      return infeasible(ReachLimit::kJointVelocity, worst,
                        "theta_dot_0 = " + formatShort(theta_dot0) + " rad/s at the target pose needs " +
                            formatShort(std::abs(raw[worst])) + " rad/s, the limit is " +
                            formatShort(lim[static_cast<std::size_t>(worst)].velocity) + " rad/s");
  }

  // The via point must lie inside the joint ranges (the approach is a straight line in joint space
  // between two points inside them, so it does too).
  const int outside = firstOutsideRange(arm, via);
  if (outside >= 0) {
    const JointLimits& l = lim[static_cast<std::size_t>(outside)];
    return infeasible(ReachLimit::kJointPosition, outside,
                      "stage 1 would have to start at " + formatShort(via[outside]) + " rad, outside [" + formatShort(l.lower) + ", " +
                          formatShort(l.upper) + "]");
  }
  // The final segment and its stop, checked as the executor checks stage 1 before it starts.
  setup.start_pose = via;
  const Stage1Check check = checkStage1(arm, setup, theta, theta_dot0);
  plan.stop_time = check.stop_time;
  if (!check.feasible)
    return infeasible(fromStage1(check.limit), check.joint,
                      "theta_dot_0 = " + formatShort(theta_dot0) + " rad/s at " + formatShort(theta) +
                          " rad is not deliverable into the target pose (" + describe(check, arm) + ")");
  plan.approach_velocities = settings.velocities(arm.dof());
  plan.approach_acceleration = settings.max_acceleration;
  JointMove approach = jointMove(current, via, plan.approach_velocities, plan.approach_acceleration);
  // The tool is held by friction only: where the move at the settings' limits would need more
  // torque from the grip than stage 1 may use, the same path is slowed (the motion's part of the
  // torque falls with the square of the duration; the weight's does not).
  const double max_torque = setup.stage1.max_grip_torque;
  GripTorque torque = approachGripTorque(arm, approach, setup, theta, settings.gravity);
  if (std::isfinite(max_torque)) {
    if (torque.weight >= max_torque)
      return infeasible(ReachLimit::kGripTorque, -1,
                        "the tool's weight alone needs " + formatShort(torque.weight) + " N m on the way to the via point, "
                        "the grip passes " + formatShort(max_torque) + " N m");
    if (torque.motion + torque.weight > max_torque && approach.duration() > 0.0) {
      // The same move slowed uniformly in time: velocities / stretch, accelerations / stretch^2
      // (either of JointMove's profiles then takes stretch times as long).
      const double stretch = std::sqrt(torque.motion / (max_torque - torque.weight)) * 1.01;
      for (double& v : plan.approach_velocities) v /= stretch;
      plan.approach_acceleration /= stretch * stretch;
      approach = jointMove(current, via, plan.approach_velocities, plan.approach_acceleration);
      torque = approachGripTorque(arm, approach, setup, theta, settings.gravity);
    }
  }
  plan.approach_grip_torque = torque.motion + torque.weight;
  plan.approach_duration = approach.duration();
  if (plan.approach_duration > settings.max_duration)
    return infeasible(ReachLimit::kDuration, -1,
                      "the approach would take " + formatShort(plan.approach_duration) + " s, more than " +
                          formatShort(settings.max_duration) + " s");
  blendApproach(arm, setup, theta, theta_dot0, settings, plan);
  plan.feasible = true;
  return plan;
}

}  // namespace

ReachPlan planReach(const ArmKinematics& arm, const Eigen::VectorXd& current, const Eigen::Isometry3d& base_T_tip,
                    const Stage1Setup& setup, double theta, double theta_dot0, const ReachSettings& settings) {
  if (current.size() != arm.dof() || !current.allFinite()) fail("the current joints must be " + formatNumber(arm.dof()) +
                                                                " finite values");
  if (!std::isfinite(theta) || !std::isfinite(theta_dot0)) fail("theta and theta_dot_0 must be finite");
  if (!(settings.max_velocity > 0.0) || !(settings.max_acceleration > 0.0) || !(settings.max_duration > 0.0))
    fail("the approach's velocity, acceleration and duration must be > 0");
  if (!(settings.max_blend >= 0.0 && settings.max_blend <= 1.0)) fail("max_blend must be in [0, 1]");
  setup.stage1.validate(arm.dof());
  // The configuration near the current one first; the arm is redundant, and a configuration found
  // from another seed may be closer in the joint that moves most (the approach's time), or
  // reachable where the first search ended at a limit.
  ReachPlan best = planToIkSolution(arm, current, solvePoseIk(arm, current, base_T_tip, settings.ik), setup, theta,
                                    theta_dot0, settings);
  for (const Eigen::VectorXd& seed : settings.ik_seeds) {
    const IkSolution ik = solvePoseIk(arm, seed, base_T_tip, settings.ik);
    if (!ik.converged) continue;
    const ReachPlan p = planToIkSolution(arm, current, ik, setup, theta, theta_dot0, settings);
    const bool better = p.feasible ? !best.feasible || p.duration() < best.duration() - 1e-6
                                   : !best.feasible && best.limit == ReachLimit::kUnreachable;
    if (better) best = p;
  }
  return best;
}

JointMove reachApproach(const ReachPlan& plan) {
  if (plan.via.size() == 0 || plan.start.size() != plan.via.size() || plan.approach_velocities.empty())
    fail("the plan has no approach");
  return jointMove(plan.start, plan.via, plan.approach_velocities, plan.approach_acceleration);
}

std::vector<ReachSample> sampleReach(const ArmKinematics& arm, const ReachPlan& plan, const Stage1Setup& setup_in,
                                     const ReachSettings& settings, double theta, double theta_dot0, double time_step) {
  if (!(time_step > 0.0)) fail("the time step must be > 0");
  if (plan.via.size() != arm.dof() || plan.start.size() != arm.dof()) fail("the plan has no via point");
  std::vector<ReachSample> out;
  // The approach is the JointMove planToIkSolution timed (the settings' limits, or slower for the
  // grip), up to where the final segment starts: blend_time before its end.
  const JointMove approach =
      jointMove(plan.start, plan.via,
                plan.approach_velocities.empty() ? settings.velocities(arm.dof()) : plan.approach_velocities,
                plan.approach_acceleration > 0.0 ? plan.approach_acceleration : settings.max_acceleration);
  const double blend = std::min(std::max(plan.blend_time, 0.0), approach.duration());
  const double T = approach.duration() - blend;
  const int steps = static_cast<int>(std::ceil(T / time_step - 1e-9));
  for (int k = 0; k < steps; ++k) {
    const double t = k * time_step;
    out.push_back({t, toEigen(approach.at(t)), toEigen(approach.velocityAt(t)), false});
  }
  Stage1Setup setup = setup_in;
  setup.start_pose = plan.via;
  integrateStage1(arm, plan.via, setup, theta, theta_dot0, plan.final_segment, time_step, T, &out,
                  Carried{&approach, blend});
  return out;
}

}  // namespace baxter_pivoting
