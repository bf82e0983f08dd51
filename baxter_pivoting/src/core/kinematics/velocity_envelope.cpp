// The velocity envelope table and its computation from the kinematics (see velocity_envelope.h).
#include "baxter_pivoting/kinematics/velocity_envelope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/execution/pivot_execution.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("velocity envelope: " + what); }

constexpr double kPi = 3.14159265358979323846;

}  // namespace

// ---- The table ------------------------------------------------------------------------------------
VelocityEnvelope::VelocityEnvelope(std::vector<double> angles, std::vector<double> max_positive,
                                   std::vector<double> max_negative)
    : angles_(std::move(angles)), max_positive_(std::move(max_positive)), max_negative_(std::move(max_negative)) {
  if (angles_.empty()) fail("no angles");
  if (max_positive_.size() != angles_.size() || max_negative_.size() != angles_.size())
    fail(std::to_string(angles_.size()) + " angles but " + std::to_string(max_positive_.size()) + " positive and " +
         std::to_string(max_negative_.size()) + " negative limits");
  for (std::size_t i = 0; i < angles_.size(); ++i) {
    if (!std::isfinite(angles_[i])) fail("angle " + std::to_string(i) + " is not finite");
    if (i > 0 && !(angles_[i] > angles_[i - 1])) fail("angles must increase strictly");
    for (double v : {max_positive_[i], max_negative_[i]})
      if (!(v >= 0.0) || std::isnan(v)) fail("limits must be >= 0 (got " + formatNumber(v) + ")");
  }
}

double VelocityEnvelope::limit(double theta, double direction) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  const std::vector<double>& v = direction >= 0.0 ? max_positive_ : max_negative_;
  if (!(theta > angles_.front())) return v.front();  // NaN lands here too: the end value
  if (theta >= angles_.back()) return v.back();
  const auto hi = std::upper_bound(angles_.begin(), angles_.end(), theta);
  const std::size_t j = static_cast<std::size_t>(hi - angles_.begin());
  if (angles_[j - 1] == theta) return v[j - 1];
  return std::min(v[j - 1], v[j]);
}

bool VelocityEnvelope::allows(double theta, double velocity, double tolerance) const {
  if (empty()) return true;
  const double lim = limit(theta, velocity);
  return std::abs(velocity) <= lim * (1.0 + tolerance) + tolerance;
}

double VelocityEnvelope::minimum(double direction) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  const std::vector<double>& v = direction >= 0.0 ? max_positive_ : max_negative_;
  return *std::min_element(v.begin(), v.end());
}

// ---- Stage 1 on the model -------------------------------------------------------------------------
void Stage1Settings::validate(int dof) const {
  auto finiteIn = [](double x, double lo, double hi, const char* name) {
    if (!std::isfinite(x) || x < lo || x > hi)
      fail(std::string(name) + " must be in [" + formatNumber(lo) + ", " + formatNumber(hi) + "] (got " + formatNumber(x) + ")");
  };
  finiteIn(rotation_fraction, 0.0, 1.0, "rotation_fraction");
  finiteIn(damping, 0.0, 1.0, "damping");
  finiteIn(horizon, 0.0, 10.0, "horizon");
  finiteIn(cruise_time, 0.0, 10.0, "cruise_time");
  finiteIn(min_twist_scale, 0.0, 1.0, "min_twist_scale");
  finiteIn(max_tracking_error, 0.0, 1.0, "max_tracking_error");
  finiteIn(time_step, 1e-5, 0.1, "time_step");
  if (!(max_linear_acceleration > 0.0)) fail("max_linear_acceleration must be > 0");
  if (!(max_angular_acceleration > 0.0)) fail("max_angular_acceleration must be > 0");
  if (!(max_distance > 0.0)) fail("max_distance must be > 0");
  if (!joint_accelerations.empty()) {
    if (static_cast<int>(joint_accelerations.size()) != dof)
      fail(std::to_string(joint_accelerations.size()) + " joint accelerations for " + std::to_string(dof) + " joints");
    for (double a : joint_accelerations)
      if (!(a > 0.0)) fail("joint accelerations must be > 0 (got " + formatNumber(a) + ")");
  }
}

std::string toString(Stage1Limit limit) {
  switch (limit) {
    case Stage1Limit::kNone: return "none";
    case Stage1Limit::kJointVelocity: return "velocity";
    case Stage1Limit::kJointPosition: return "position";
    case Stage1Limit::kTravel: return "travel";
    case Stage1Limit::kTracking: return "tracking";
  }
  return "?";
}

namespace {

/// The tip twist (base frame) that moves the pivot frame by `v` / `omega` given in the pivot frame.
Eigen::Matrix<double, 6, 1> tipTwist(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::Isometry3d& tip_T_pivot,
                                     const PivotPointVelocity& v, double scale) {
  const Eigen::Isometry3d base_T_tip = arm.forward(q);
  const Eigen::Isometry3d base_T_pivot = base_T_tip * tip_T_pivot;
  const Eigen::Vector3d w = scale * (base_T_pivot.linear() * Eigen::Vector3d(0.0, 0.0, v.omega_z));
  Eigen::Matrix<double, 6, 1> twist;
  twist.head<3>() = scale * (base_T_pivot.linear() * Eigen::Vector3d(v.v_x, v.v_y, 0.0)) +
                    w.cross(base_T_tip.translation() - base_T_pivot.translation());
  twist.tail<3>() = w;
  return twist;
}

/// theta_dot_0 an instantaneous stop gives from joint velocities qd at q (Eq. 7 generalised).
double deliveredVelocity(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const Eigen::Isometry3d& tip_T_pivot, double theta, double radius) {
  const Eigen::Matrix<double, 6, 1> twist = arm.jacobianAt(q, tip_T_pivot) * qd;
  const Eigen::Matrix3d pivot_R_base = (arm.forward(q) * tip_T_pivot).linear().transpose();
  const Eigen::Vector3d v = pivot_R_base * twist.head<3>(), w = pivot_R_base * twist.tail<3>();
  return angularVelocityFromGripper(v.x(), v.y(), w.z(), theta, radius);
}

/// Why the damped least-squares map scaled the twist down: the joint with the largest velocity
/// ratio when a velocity limit binds, else the one closest to a position limit within the horizon.
void bindingJoint(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::Matrix<double, 6, 1>& twist,
                  const Stage1Settings& s, Stage1Check* check) {
  double scale = 1.0;
  const Eigen::VectorXd qd = arm.twistToJointVelocities(q, twist, s.damping, 0.0, &scale);
  const std::vector<JointLimits>& lim = arm.limits();
  if (scale < s.min_twist_scale) {
    check->limit = Stage1Limit::kJointVelocity;
    double worst = 0.0;
    for (int i = 0; i < arm.dof(); ++i) {
      const double r = std::abs(qd[i]) / lim[static_cast<std::size_t>(i)].velocity;
      if (r > worst) worst = r, check->joint = i;
    }
    return;
  }
  check->limit = Stage1Limit::kJointPosition;
  double worst = std::numeric_limits<double>::infinity();
  for (int i = 0; i < arm.dof(); ++i) {
    if (qd[i] == 0.0) continue;
    const JointLimits& l = lim[static_cast<std::size_t>(i)];
    const double room = (qd[i] > 0.0 ? l.upper - q[i] : q[i] - l.lower) / std::abs(qd[i]);
    if (room < worst) worst = room, check->joint = i;
  }
}

}  // namespace

Stage1Check checkStage1(const ArmKinematics& arm, const Stage1Setup& setup, double theta, double theta_dot0) {
  const Stage1Settings& s = setup.stage1;
  s.validate(arm.dof());
  if (setup.start_pose.size() != arm.dof()) fail("the start pose has " + std::to_string(setup.start_pose.size()) + " joints");
  if (!std::isfinite(theta) || !std::isfinite(theta_dot0)) fail("theta and theta_dot_0 must be finite");
  const PivotPointVelocity v = stage1Velocity(theta_dot0, theta, setup.tool_radius, s.rotation_fraction);

  Stage1Check check;
  Eigen::VectorXd q = setup.start_pose;
  // Ramp: the executor's pivot-point limits, and every joint's acceleration for the joint
  // velocities the full twist needs at the start pose (a cosine ramp peaks at pi/2 its mean).
  double ramp = 0.0;
  if (std::isfinite(s.max_linear_acceleration)) ramp = std::max(ramp, 0.5 * kPi * v.linearSpeed() / s.max_linear_acceleration);
  if (std::isfinite(s.max_angular_acceleration)) ramp = std::max(ramp, 0.5 * kPi * std::abs(v.omega_z) / s.max_angular_acceleration);
  if (!s.joint_accelerations.empty()) {
    const Eigen::VectorXd qd0 = arm.twistToJointVelocities(q, tipTwist(arm, q, setup.tip_T_pivot, v, 1.0), s.damping, 0.0, nullptr);
    for (int i = 0; i < arm.dof(); ++i) ramp = std::max(ramp, 0.5 * kPi * std::abs(qd0[i]) / s.joint_accelerations[static_cast<std::size_t>(i)]);
  }
  Stage1Profile profile;
  profile.ramp_time = ramp;
  profile.cruise_time = s.cruise_time;
  check.ramp_time = ramp;

  const double end = profile.stopTime();
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(arm.dof());
  // Steps of at most time_step, ending exactly at the stop command.
  const int steps = std::max(1, static_cast<int>(std::ceil(end / s.time_step)));
  const double dt = end / steps;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const double scale_t = profile.scaleAt(t);
    if (scale_t <= 0.0) continue;
    const Eigen::Matrix<double, 6, 1> twist = tipTwist(arm, q, setup.tip_T_pivot, v, scale_t);
    double scale = 1.0;
    qd = arm.twistToJointVelocities(q, twist, s.damping, s.horizon, &scale);
    check.min_scale = std::min(check.min_scale, scale);
    if (scale < s.min_twist_scale - 1e-9) {
      bindingJoint(arm, q, twist, s, &check);
      return check;
    }
    if (k < steps) {
      q += qd * dt;
      check.travel += scale_t * v.linearSpeed() * dt;
    }
  }
  check.peak_velocity = qd;
  if (check.travel > s.max_distance) {
    check.limit = Stage1Limit::kTravel;
    return check;
  }
  check.delivered = deliveredVelocity(arm, q, qd, setup.tip_T_pivot, theta, setup.tool_radius);
  if (std::abs(check.delivered - theta_dot0) > s.max_tracking_error * std::abs(theta_dot0) + 1e-9) {
    check.limit = Stage1Limit::kTracking;
    return check;
  }
  // Stage 2: every joint decelerates at its limit; the stop must stay inside the position limits.
  if (!s.joint_accelerations.empty()) {
    for (int i = 0; i < arm.dof(); ++i) {
      const double a = s.joint_accelerations[static_cast<std::size_t>(i)];
      check.stop_time = std::max(check.stop_time, std::abs(qd[i]) / a);
      const double stop_at = q[i] + qd[i] * std::abs(qd[i]) / (2.0 * a);
      const JointLimits& l = arm.limits()[static_cast<std::size_t>(i)];
      if (stop_at > l.upper || stop_at < l.lower) {
        check.limit = Stage1Limit::kJointPosition;
        check.joint = i;
        return check;
      }
    }
  }
  check.feasible = true;
  return check;
}

EnvelopePoint maxInitialVelocity(const ArmKinematics& arm, const Stage1Setup& setup, double theta, int direction,
                                 double cap, double resolution) {
  if (direction != 1 && direction != -1) fail("direction must be +1 or -1");
  if (!(cap > 0.0) || !std::isfinite(cap)) fail("the search cap must be finite and > 0");
  if (!(resolution > 0.0)) fail("the resolution must be > 0");
  EnvelopePoint p;
  p.theta = theta;
  p.direction = direction;
  const Stage1Check top = checkStage1(arm, setup, theta, direction * cap);
  if (top.feasible) {
    p.max_velocity = cap;
    p.binding = top;
    p.binding.limit = Stage1Limit::kNone;
    p.at_limit = top;
    return p;
  }
  // Feasibility is monotone in the speed for these limits (a faster twist needs proportionally
  // faster joints, a longer ramp and more room), so bisection finds the edge.
  double lo = 0.0, hi = cap;
  Stage1Check lo_check, hi_check = top;
  while (hi - lo > resolution) {
    const double mid = 0.5 * (lo + hi);
    const Stage1Check c = checkStage1(arm, setup, theta, direction * mid);
    if (c.feasible) {
      lo = mid;
      lo_check = c;
    } else {
      hi = mid;
      hi_check = c;
    }
  }
  p.max_velocity = lo;
  p.binding = hi_check;
  p.at_limit = lo > 0.0 ? lo_check : checkStage1(arm, setup, theta, 0.0);
  return p;
}

VelocityEnvelope computeVelocityEnvelope(const ArmKinematics& arm, const Stage1Setup& setup,
                                         const std::vector<double>& angles, double cap,
                                         std::vector<EnvelopePoint>* points) {
  std::vector<double> pos, neg;
  if (points) points->clear();
  for (double theta : angles) {
    const EnvelopePoint up = maxInitialVelocity(arm, setup, theta, 1, cap);
    const EnvelopePoint down = maxInitialVelocity(arm, setup, theta, -1, cap);
    pos.push_back(up.max_velocity);
    neg.push_back(down.max_velocity);
    if (points) {
      points->push_back(up);
      points->push_back(down);
    }
  }
  return VelocityEnvelope(angles, pos, neg);
}

Eigen::Vector3d pivotAxis(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::Isometry3d& tip_T_pivot) {
  return (arm.forward(q) * tip_T_pivot).linear().col(2);
}

}  // namespace baxter_pivoting
