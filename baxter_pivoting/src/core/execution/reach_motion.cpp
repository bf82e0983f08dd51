#include "baxter_pivoting/execution/reach_motion.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {

void fail(const std::string& what) { throw std::invalid_argument("reach: " + what); }

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(4);
  os << x;
  return os.str();
}

/// [position; rotation vector] taking `from` to `to`, both in the base frame.
Eigen::Matrix<double, 6, 1> poseDelta(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = to.translation() - from.translation();
  const Eigen::AngleAxisd aa(to.linear() * from.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

double lowerBound(const JointLimits& l, double margin) {
  return std::isfinite(l.lower) ? l.lower + margin : l.lower;
}
double upperBound(const JointLimits& l, double margin) {
  return std::isfinite(l.upper) ? l.upper - margin : l.upper;
}

std::string jointList(const ArmKinematics& arm, const std::vector<int>& joints) {
  std::string s;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (i > 0) s += ", ";
    s += arm.jointNames()[static_cast<std::size_t>(joints[i])];
  }
  return s;
}

/// The approach's remaining motion that a blended final segment carries: the approach `move`
/// still runs for `blend` s when stage 1 starts, and its velocity adds to stage 1's.
struct Carried {
  const JointMove* move = nullptr;
  double blend = 0.0;
  bool active() const { return move != nullptr && blend > 0.0; }
  /// s into the approach at `t` s into the final segment.
  double approachTime(double t) const { return move->duration() - blend + t; }
};

Eigen::VectorXd toEigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// Stage 1 on the model, as checkStage1 integrates it: `steps` explicit steps ending exactly at the
/// stop command. Blended (`carried` active), it starts where the approach is `blend` s before its
/// end, and the approach's velocity adds to stage 1's until it ends (ReachPlan::blend_time);
/// else it starts at `via`, at rest. The samples (t from the final segment's start, plus t0) in
/// *out when not null.
Eigen::VectorXd integrateStage1(const ArmKinematics& arm, const Eigen::VectorXd& via, const Stage1Setup& setup,
                                double theta, double theta_dot0, const Stage1Profile& profile, double time_step,
                                double t0, std::vector<ReachSample>* out, const Carried& carried = Carried()) {
  const double end = profile.stopTime();
  const int steps = std::max(1, static_cast<int>(std::ceil(end / time_step)));
  const double dt = end / steps;
  Eigen::VectorXd q = carried.active() ? toEigen(carried.move->at(carried.approachTime(0.0))) : via;
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(arm.dof());
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const double s = profile.scaleAt(t);
    double scale = 1.0;
    qd = s > 0.0 ? stage1JointVelocities(arm, q, setup, theta, theta_dot0, s, &scale) : Eigen::VectorXd::Zero(arm.dof());
    if (carried.active() && t < carried.blend) qd += toEigen(carried.move->velocityAt(carried.approachTime(t)));
    if (out) out->push_back({t0 + t, q, qd, true});
    if (k < steps) q += qd * dt;
  }
  return q;
}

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

std::vector<double> toStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

/// JointMove (std::vector based) between two joint vectors.
JointMove jointMove(const Eigen::VectorXd& from, const Eigen::VectorXd& to, const std::vector<double>& velocity,
                    double acceleration) {
  return JointMove(toStd(from), toStd(to), velocity, acceleration);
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

PoseError poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  PoseError e;
  e.position = (a.translation() - b.translation()).norm();
  e.orientation = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  return e;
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

IkSolution solvePoseIk(const ArmKinematics& arm, const Eigen::VectorXd& seed, const Eigen::Isometry3d& base_T_tip,
                       const IkSettings& s) {
  if (seed.size() != arm.dof()) fail("the seed has " + formatNumber(seed.size()) + " joints, the arm " +
                                     formatNumber(arm.dof()));
  if (!seed.allFinite() || !base_T_tip.matrix().allFinite()) fail("the seed and the target pose must be finite");
  if (!(s.damping >= 0.0) || !(s.max_step > 0.0) || s.max_iterations < 1 || !(s.position_tolerance > 0.0) ||
      !(s.orientation_tolerance > 0.0) || !(s.limit_margin >= 0.0))
    fail("bad IK settings");
  const std::vector<JointLimits>& lim = arm.limits();
  IkSolution sol;
  sol.q = seed;
  for (int i = 0; i < arm.dof(); ++i)
    sol.q[i] = std::min(std::max(sol.q[i], lowerBound(lim[static_cast<std::size_t>(i)], s.limit_margin)),
                        upperBound(lim[static_cast<std::size_t>(i)], s.limit_margin));
  for (int it = 0; it < s.max_iterations; ++it) {
    const Eigen::Isometry3d now = arm.forward(sol.q);
    sol.error = poseError(now, base_T_tip);
    if (sol.error.position < s.position_tolerance && sol.error.orientation < s.orientation_tolerance) {
      sol.converged = true;
      break;
    }
    const Eigen::Matrix<double, 6, 1> e = poseDelta(now, base_T_tip);
    Eigen::Matrix<double, 6, Eigen::Dynamic> j = arm.jacobian(sol.q);
    // A joint at its limit that the step would push further out is taken out of the solve, so the
    // other joints make up for it instead of the step being wasted on the clamp.
    Eigen::VectorXd dq;
    for (int pass = 0; pass < 2; ++pass) {
      Eigen::Matrix<double, 6, 6> jjt = j * j.transpose();
      jjt.diagonal().array() += s.damping * s.damping;
      dq = j.transpose() * jjt.ldlt().solve(e);
      bool changed = false;
      for (int i = 0; i < arm.dof(); ++i) {
        const JointLimits& l = lim[static_cast<std::size_t>(i)];
        const bool at_lower = sol.q[i] <= lowerBound(l, s.limit_margin) + 1e-9 && dq[i] < 0.0;
        const bool at_upper = sol.q[i] >= upperBound(l, s.limit_margin) - 1e-9 && dq[i] > 0.0;
        if ((at_lower || at_upper) && j.col(i).squaredNorm() > 0.0) {
          j.col(i).setZero();
          changed = true;
        }
      }
      if (!changed) break;
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > s.max_step) dq *= s.max_step / largest;
    sol.q += dq;
    for (int i = 0; i < arm.dof(); ++i) {
      const JointLimits& l = lim[static_cast<std::size_t>(i)];
      sol.q[i] = std::min(std::max(sol.q[i], lowerBound(l, s.limit_margin)), upperBound(l, s.limit_margin));
    }
  }
  if (!sol.converged) sol.error = poseError(arm.forward(sol.q), base_T_tip);
  for (int i = 0; i < arm.dof(); ++i) {
    const JointLimits& l = lim[static_cast<std::size_t>(i)];
    if (sol.q[i] <= lowerBound(l, s.limit_margin) + 1e-6 || sol.q[i] >= upperBound(l, s.limit_margin) - 1e-6)
      sol.limited_joints.push_back(i);
  }
  return sol;
}

namespace {

/// The torque the grip passes to the tool at one instant of a joint motion (approachGripTorque).
GripTorque gripTorqueAt(const ArmKinematics& arm, const Stage1Setup& setup, double theta, const Eigen::Vector3d& gravity,
                        const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const double r = setup.tool_radius;
  const double j = setup.tool_inertia + setup.tool_mass * r * r;  // about the pivot
  const Eigen::Vector3d r_perp(-std::sin(theta), std::cos(theta), 0.0);
  const double h = 1e-4;  // s, for the rate of the Jacobian along the motion
  const Eigen::Matrix<double, 6, Eigen::Dynamic> jac = arm.jacobianAt(q, setup.tip_T_pivot);
  const Eigen::Matrix<double, 6, Eigen::Dynamic> jdot =
      (arm.jacobianAt(q + qd * h, setup.tip_T_pivot) - arm.jacobianAt(q - qd * h, setup.tip_T_pivot)) / (2.0 * h);
  const Eigen::Matrix<double, 6, 1> acc = jac * qdd + jdot * qd;  // base frame: [a; alpha]
  const Eigen::Matrix3d base_R_pivot = (arm.forward(q) * setup.tip_T_pivot).linear();
  const Eigen::Vector3d a = base_R_pivot.transpose() * acc.head<3>();
  const Eigen::Vector3d alpha = base_R_pivot.transpose() * acc.tail<3>();
  const Eigen::Vector3d g = base_R_pivot.transpose() * gravity;
  GripTorque out;
  out.motion = std::abs(j * alpha.z() + setup.tool_mass * r * a.dot(r_perp));
  out.weight = std::abs(setup.tool_mass * r * g.dot(r_perp));
  return out;
}

}  // namespace

GripTorque approachGripTorque(const ArmKinematics& arm, const JointMove& move, const Stage1Setup& setup, double theta,
                              const Eigen::Vector3d& gravity, int samples) {
  if (samples < 2) fail("the grip torque needs at least 2 samples");
  const double T = move.duration();
  const double h = 1e-4;  // s, for the move's acceleration from its velocity
  GripTorque out;
  for (int k = 0; k <= samples; ++k) {
    const double t = T * k / samples;
    const Eigen::VectorXd q = toEigen(move.at(t));
    const Eigen::VectorXd qd = toEigen(move.velocityAt(t));
    // The move's acceleration from its velocity (a cosine profile: smooth inside the move).
    const double dt = std::min(h, 0.5 * T);
    const Eigen::VectorXd qdd =
        T > 0.0 ? ((toEigen(move.velocityAt(std::min(t + dt, T))) - toEigen(move.velocityAt(std::max(t - dt, 0.0)))) /
                   (std::min(t + dt, T) - std::max(t - dt, 0.0)))
                      .eval()
                : Eigen::VectorXd::Zero(q.size()).eval();
    const GripTorque at = gripTorqueAt(arm, setup, theta, gravity, q, qd, qdd);
    out.motion = std::max(out.motion, at.motion);
    out.weight = std::max(out.weight, at.weight);
  }
  return out;
}

std::string targetPoseProblem(const std::string& frame_id, const Eigen::Vector3d& position,
                              const Eigen::Vector4d& quaternion_xyzw, unsigned reach_mode) {
  if (frame_id.empty()) return "the target pose has no frame_id";
  if (!position.allFinite()) return "the target pose's position is not finite";
  if (!quaternion_xyzw.allFinite()) return "the target pose's orientation is not finite";
  // A client's quaternion is rounded, but one far from unit length is a mistake, not a rotation.
  if (std::abs(quaternion_xyzw.norm() - 1.0) > 1e-3)
    return "the target pose's quaternion has length " + fmt(quaternion_xyzw.norm()) + ", not 1";
  if (reach_mode > 1) return "reach_mode " + formatNumber(reach_mode) + " is neither 0 (must combine) nor 1 (may fall back)";
  return "";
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
                      "the closest configuration leaves the gripper " + fmt(ik.error.position) + " m / " +
                          fmt(ik.error.orientation) + " rad from the pose, " + at);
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
    int worst = 0;
    for (int i = 1; i < arm.dof(); ++i)
      if (std::abs(raw[i]) / lim[static_cast<std::size_t>(i)].velocity >
          std::abs(raw[worst]) / lim[static_cast<std::size_t>(worst)].velocity)
        worst = i;
    if (std::abs(raw[worst]) > lim[static_cast<std::size_t>(worst)].velocity)
      return infeasible(ReachLimit::kJointVelocity, worst,
                        "theta_dot_0 = " + fmt(theta_dot0) + " rad/s at the target pose needs " +
                            fmt(std::abs(raw[worst])) + " rad/s, the limit is " +
                            fmt(lim[static_cast<std::size_t>(worst)].velocity) + " rad/s");
  }

  // The via point must lie inside the joint ranges (the approach is a straight line in joint space
  // between two points inside them, so it does too).
  for (int i = 0; i < arm.dof(); ++i) {
    const JointLimits& l = lim[static_cast<std::size_t>(i)];
    if (via[i] < l.lower || via[i] > l.upper)
      return infeasible(ReachLimit::kJointPosition, i,
                        "stage 1 would have to start at " + fmt(via[i]) + " rad, outside [" + fmt(l.lower) + ", " +
                            fmt(l.upper) + "]");
  }
  // The final segment and its stop, checked as the executor checks stage 1 before it starts.
  setup.start_pose = via;
  const Stage1Check check = checkStage1(arm, setup, theta, theta_dot0);
  plan.stop_time = check.stop_time;
  if (!check.feasible)
    return infeasible(fromStage1(check.limit), check.joint,
                      "theta_dot_0 = " + fmt(theta_dot0) + " rad/s at " + fmt(theta) +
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
                        "the tool's weight alone needs " + fmt(torque.weight) + " N m on the way to the via point, "
                        "the grip passes " + fmt(max_torque) + " N m");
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
                      "the approach would take " + fmt(plan.approach_duration) + " s, more than " +
                          fmt(settings.max_duration) + " s");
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
         fmt(ik.error.position) + " m / " + fmt(ik.error.orientation) + " rad from the pose" +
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
    out.problem = toString(ReachLimit::kDuration) + ": the move to the pose would take " + fmt(std::max(there, back)) +
                  " s, more than " + fmt(settings.max_duration) + " s";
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
