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

/// A per-angle table for both directions (`what`, e.g. "stop decelerations"): one value per angle
/// (`count`) in each, every one `valid` (`rule` says how in the message).
template <typename Valid>
void checkPerAngle(const std::string& what, const std::vector<double>& positive, const std::vector<double>& negative,
                   std::size_t count, const char* rule, Valid valid) {
  if (positive.size() != count || negative.size() != count)
    fail(what + ": " + formatNumber(positive.size()) + " and " + formatNumber(negative.size()) + " for " +
         formatNumber(count) + " angles");
  for (const auto* v : {&positive, &negative})
    for (double x : *v)
      if (!valid(x)) fail(what + " must be " + rule + " (got " + formatNumber(x) + ")");
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

// ---- The table ------------------------------------------------------------------------------------
VelocityEnvelope::VelocityEnvelope(std::vector<double> angles, std::vector<double> max_positive,
                                   std::vector<double> max_negative)
    : angles_(std::move(angles)), max_positive_(std::move(max_positive)), max_negative_(std::move(max_negative)) {
  if (angles_.empty()) fail("no angles");
  if (max_positive_.size() != angles_.size() || max_negative_.size() != angles_.size())
    fail(formatNumber(angles_.size()) + " angles but " + formatNumber(max_positive_.size()) + " positive and " +
         formatNumber(max_negative_.size()) + " negative limits");
  for (std::size_t i = 0; i < angles_.size(); ++i) {
    if (!std::isfinite(angles_[i])) fail("angle " + formatNumber(i) + " is not finite");
    if (i > 0 && !(angles_[i] > angles_[i - 1])) fail("angles must increase strictly");
    for (double v : {max_positive_[i], max_negative_[i]})
      if (!(v >= 0.0) || std::isnan(v)) fail("limits must be >= 0 (got " + formatNumber(v) + ")");
  }
}

double VelocityEnvelope::limit(double theta, double direction) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  const std::vector<double>& v = direction >= 0.0 ? max_positive_ : max_negative_;
  if (std::isnan(theta)) return 0.0;  // nowhere: nothing is deliverable
  if (theta <= angles_.front()) return v.front();
  if (theta >= angles_.back()) return v.back();
  const auto hi = std::upper_bound(angles_.begin(), angles_.end(), theta);
  const std::size_t j = static_cast<std::size_t>(hi - angles_.begin());
  if (angles_[j - 1] == theta) return v[j - 1];
  return std::min(v[j - 1], v[j]);
}

bool withinVelocityLimit(double velocity, double limit, double tolerance) {
  return std::isfinite(velocity) && std::abs(velocity) <= limit * (1.0 + tolerance) + tolerance;
}

bool VelocityEnvelope::allows(double theta, double velocity, double tolerance) const {
  if (empty()) return std::isfinite(velocity);
  return withinVelocityLimit(velocity, limit(theta, velocity), tolerance);
}

void VelocityEnvelope::scaleLimits(double factor) {
  if (!(factor > 0.0 && factor <= 1.0)) fail("the limits' scale must be in (0, 1] (got " + formatNumber(factor) + ")");
  for (auto* v : {&max_positive_, &max_negative_})
    for (double& x : *v) x *= factor;
}

double VelocityEnvelope::minimum(double direction) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  const std::vector<double>& v = direction >= 0.0 ? max_positive_ : max_negative_;
  return *std::min_element(v.begin(), v.end());
}

void VelocityEnvelope::setRotationFractions(std::vector<double> positive, std::vector<double> negative) {
  checkPerAngle("rotation fractions", positive, negative, angles_.size(), "in [0, 1]",
                [](double f) { return f >= 0.0 && f <= 1.0; });
  fraction_positive_ = std::move(positive);
  fraction_negative_ = std::move(negative);
}

std::size_t VelocityEnvelope::nearestAngle(double theta) const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < angles_.size(); ++i)
    if (std::abs(angles_[i] - theta) < std::abs(angles_[best] - theta)) best = i;
  return best;
}

double VelocityEnvelope::atNearestAngle(const std::vector<double>& positive, const std::vector<double>& negative,
                                        double theta, double direction, double fallback) const {
  if (positive.empty() || !std::isfinite(theta)) return fallback;
  const std::size_t best = nearestAngle(theta);
  return direction >= 0.0 ? positive[best] : negative[best];
}

double VelocityEnvelope::rotationFraction(double theta, double direction, double fallback) const {
  return atNearestAngle(fraction_positive_, fraction_negative_, theta, direction, fallback);
}

void VelocityEnvelope::setStopDecelerations(std::vector<double> positive, std::vector<double> negative) {
  checkPerAngle("stop decelerations", positive, negative, angles_.size(), "> 0", [](double b) { return b > 0.0; });
  stop_positive_ = std::move(positive);
  stop_negative_ = std::move(negative);
}

double VelocityEnvelope::stopDeceleration(double theta, double direction, double fallback) const {
  return atNearestAngle(stop_positive_, stop_negative_, theta, direction, fallback);
}

void VelocityEnvelope::setStopShares(std::vector<double> turn_positive, std::vector<double> turn_negative,
                                     std::vector<double> along_positive, std::vector<double> along_negative) {
  auto share = [](double x) { return std::abs(x) <= kMaxStopShare; };
  const std::string bound = "within +-" + formatNumber(kMaxStopShare);
  checkPerAngle("stop turn shares", turn_positive, turn_negative, angles_.size(), bound.c_str(), share);
  checkPerAngle("stop along shares", along_positive, along_negative, angles_.size(), bound.c_str(), share);
  turn_positive_ = std::move(turn_positive);
  turn_negative_ = std::move(turn_negative);
  along_positive_ = std::move(along_positive);
  along_negative_ = std::move(along_negative);
}

void VelocityEnvelope::setRampAccelerations(std::vector<double> positive, std::vector<double> negative) {
  checkPerAngle("ramp accelerations", positive, negative, angles_.size(), ">= 0 and finite",
                [](double a) { return a >= 0.0 && std::isfinite(a); });
  ramp_positive_ = std::move(positive);
  ramp_negative_ = std::move(negative);
}

double VelocityEnvelope::rampAcceleration(double theta, double direction, double fallback) const {
  return atNearestAngle(ramp_positive_, ramp_negative_, theta, direction, fallback);
}

void VelocityEnvelope::clearStopShares() {
  for (auto* v : {&turn_positive_, &turn_negative_, &along_positive_, &along_negative_}) v->clear();
}

bool VelocityEnvelope::stopShares(double theta, double direction, double* turn, double* along) const {
  if (turn_positive_.empty() || !std::isfinite(theta)) return false;
  const std::size_t best = nearestAngle(theta);
  *turn = direction >= 0.0 ? turn_positive_[best] : turn_negative_[best];
  *along = direction >= 0.0 ? along_positive_[best] : along_negative_[best];
  return true;
}

StopProfile stopFor(const VelocityEnvelope& envelope, bool from_envelope, const StopProfile& configured, double theta,
                    double velocity) {
  StopProfile s = configured;
  if (from_envelope) {
    s.deceleration = envelope.stopDeceleration(theta, velocity, configured.deceleration);
    envelope.stopShares(theta, velocity, &s.turn_share, &s.along_share);
    if (configured.grip_distance > 0.0)
      s.ramp_acceleration = envelope.rampAcceleration(theta, velocity, configured.ramp_acceleration);
  }
  return s;
}

double Stage1Setup::couplingLength() const {
  ToolParameters tool;
  tool.radius = tool_radius;
  tool.mass = tool_mass;
  tool.inertia = tool_inertia;
  return baxter_pivoting::couplingLength(tool, coupling);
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
  if (!(max_stop_time > 0.0)) fail("max_stop_time must be > 0");
  if (!(max_grip_torque > 0.0)) fail("max_grip_torque must be > 0");
  if (!joint_accelerations.empty()) {
    if (static_cast<int>(joint_accelerations.size()) != dof)
      fail(formatNumber(joint_accelerations.size()) + " joint accelerations for " + formatNumber(dof) + " joints");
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
    case Stage1Limit::kStopTime: return "stop time";
  }
  return "?";
}

std::string describe(const Stage1Check& check, const ArmKinematics& arm) {
  if (check.feasible) return "deliverable";
  const std::string joint = check.joint >= 0 && check.joint < arm.dof()
                                ? arm.jointNames()[static_cast<std::size_t>(check.joint)]
                                : std::string("?");
  switch (check.limit) {
    case Stage1Limit::kJointVelocity: return "the velocity limit of " + joint + " binds";
    case Stage1Limit::kJointPosition: return "the position limit of " + joint + " binds";
    case Stage1Limit::kTravel:
      return "the pivot point would travel " + formatNumber(check.travel) + " m, more than max_distance";
    case Stage1Limit::kTracking:
      return "the joints deliver only " + formatNumber(check.delivered) + " rad/s (the arm cannot make this motion here)";
    case Stage1Limit::kStopTime:
      return "the stop would take " + formatNumber(check.stop_time) + " s (" + joint + "), more than max_stop_time";
    case Stage1Limit::kNone: break;
  }
  return "not deliverable";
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

/// The pivot frame's twist per joint velocity, both halves in the pivot frame (rows v_x v_y v_z
/// w_x w_y w_z).
Eigen::Matrix<double, 6, Eigen::Dynamic> pivotJacobian(const ArmKinematics& arm, const Eigen::VectorXd& q,
                                                       const Eigen::Isometry3d& tip_T_pivot) {
  const Eigen::Matrix3d pivot_R_base = (arm.forward(q) * tip_T_pivot).linear().transpose();
  Eigen::Matrix<double, 6, Eigen::Dynamic> j = arm.jacobianAt(q, tip_T_pivot);
  j.topRows<3>() = pivot_R_base * j.topRows<3>();
  j.bottomRows<3>() = pivot_R_base * j.bottomRows<3>();
  return j;
}

/// How joint velocities qd at q move the pivot point and turn the gripper, split at the tool angle
/// theta (pivot_dynamics.h): across + turn is the theta_dot_0 an instantaneous stop gives (Eq. 7
/// generalised).
PivotMotionShares motionShares(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               const Eigen::Isometry3d& tip_T_pivot, double theta, double radius) {
  const Eigen::Matrix<double, 6, 1> t = pivotJacobian(arm, q, tip_T_pivot) * qd;
  return pivotMotionShares(t[0], t[1], t[5], theta, radius);
}

/// One uniform factor so that no joint passes its velocity limit, nor reaches a position limit
/// within `horizon` s (the same rule as ArmKinematics::twistToJointVelocities).
double limitScale(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double horizon) {
  double s = 1.0;
  for (int i = 0; i < arm.dof(); ++i) {
    const JointLimits& l = arm.limits()[static_cast<std::size_t>(i)];
    const double v = std::abs(qd[i]);
    if (v > l.velocity) s = std::min(s, l.velocity / v);
    if (horizon > 0.0 && qd[i] != 0.0) {
      const double room = qd[i] > 0.0 ? l.upper - q[i] : q[i] - l.lower;
      if (v * horizon > room) s = std::min(s, std::max(0.0, room) / (v * horizon));
    }
  }
  return s;
}

/// Law kEq7 before any limit: the velocity-limit-weighted damped least-norm joint velocities with
/// v . r_perp / r + w_z = theta_dot_0 and v_z = w_x = w_y = 0 in the pivot frame.
Eigen::VectorXd eq7JointVelocities(const ArmKinematics& arm, const Eigen::VectorXd& q, const Stage1Setup& setup,
                                   double theta, double theta_dot0) {
  const Eigen::Matrix<double, 6, Eigen::Dynamic> j = pivotJacobian(arm, q, setup.tip_T_pivot);
  Eigen::Matrix<double, 4, Eigen::Dynamic> a(4, arm.dof());
  a.row(0) = (-std::sin(theta) * j.row(0) + std::cos(theta) * j.row(1)) / setup.couplingLength() + j.row(5);
  a.row(1) = j.row(2);
  a.row(2) = j.row(3);
  a.row(3) = j.row(4);
  // Each joint weighted by the speed it may really use: its velocity limit, or less when it could
  // not stop from that within max_stop_time (the shoulder's 1.5 rad/s at 20 rad/s^2 takes 0.075 s).
  Eigen::VectorXd w = arm.velocityLimitWeights();
  const Stage1Settings& st = setup.stage1;
  if (std::isfinite(st.max_stop_time))
    for (std::size_t i = 0; i < st.joint_accelerations.size(); ++i) {
      const Eigen::Index k = static_cast<Eigen::Index>(i);
      w[k] = std::min(w[k], st.joint_accelerations[i] * st.max_stop_time);
    }
  const Eigen::Matrix<double, 4, Eigen::Dynamic> aw = a * w.asDiagonal();
  Eigen::Matrix4d aat = aw * aw.transpose();
  aat.diagonal().array() += setup.stage1.damping * setup.stage1.damping;
  const Eigen::Vector4d b(theta_dot0, 0.0, 0.0, 0.0);
  return w.asDiagonal() * (aw.transpose() * aat.ldlt().solve(b));
}

/// Unlimited joint velocities for the full theta_dot_0 (or a ramp fraction of it).
Eigen::VectorXd rawJointVelocities(const ArmKinematics& arm, const Eigen::VectorXd& q, const Stage1Setup& setup,
                                   double theta, double theta_dot0, double ramp_scale) {
  const Stage1Settings& s = setup.stage1;
  if (s.law == Stage1Law::kEq7) return eq7JointVelocities(arm, q, setup, theta, ramp_scale * theta_dot0);
  const PivotPointVelocity v = stage1Velocity(theta_dot0, theta, setup.couplingLength(), s.rotation_fraction);
  const Eigen::Matrix<double, 6, 1> twist = tipTwist(arm, q, setup.tip_T_pivot, v, ramp_scale);
  // ArmKinematics::twistToJointVelocities's damped least squares, before its scaling (which
  // limitScale applies with the binding joint known).
  const Eigen::Matrix<double, 6, Eigen::Dynamic> jac = arm.jacobian(q);
  Eigen::Matrix<double, 6, 6> jjt = jac * jac.transpose();
  jjt.diagonal().array() += s.damping * s.damping;
  return jac.transpose() * jjt.ldlt().solve(twist);
}

/// Which limit made the scale drop: the joint with the largest velocity ratio when a velocity
/// limit binds, else the one closest (in time) to a position limit.
void bindingJoint(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& raw,
                  const Stage1Settings& s, Stage1Check* check) {
  const std::vector<JointLimits>& lim = arm.limits();
  if (limitScale(arm, q, raw, 0.0) < s.min_twist_scale - 1e-9) {
    check->limit = Stage1Limit::kJointVelocity;
    double worst = 0.0;
    for (int i = 0; i < arm.dof(); ++i) {
      const double r = std::abs(raw[i]) / lim[static_cast<std::size_t>(i)].velocity;
      if (r > worst) {
        worst = r;
        check->joint = i;
      }
    }
    return;
  }
  check->limit = Stage1Limit::kJointPosition;
  double worst = std::numeric_limits<double>::infinity();
  for (int i = 0; i < arm.dof(); ++i) {
    if (raw[i] == 0.0) continue;
    const JointLimits& l = lim[static_cast<std::size_t>(i)];
    const double room = (raw[i] > 0.0 ? l.upper - q[i] : q[i] - l.lower) / std::abs(raw[i]);
    if (room < worst) {
      worst = room;
      check->joint = i;
    }
  }
}

}  // namespace

Eigen::VectorXd stage1JointVelocities(const ArmKinematics& arm, const Eigen::VectorXd& q, const Stage1Setup& setup,
                                      double theta, double theta_dot0, double ramp_scale, double* scale) {
  if (!std::isfinite(theta) || !std::isfinite(theta_dot0) || !std::isfinite(ramp_scale))
    fail("theta, theta_dot_0 and the ramp scale must be finite");
  const Eigen::VectorXd raw = rawJointVelocities(arm, q, setup, theta, theta_dot0, ramp_scale);
  const double s = limitScale(arm, q, raw, setup.stage1.horizon);
  if (scale) *scale = s;
  return raw * s;
}

double stage1RampTime(const ArmKinematics& arm, const Stage1Setup& setup, double theta, double theta_dot0) {
  const Stage1Settings& s = setup.stage1;
  const Eigen::VectorXd qd = rawJointVelocities(arm, setup.start_pose, setup, theta, theta_dot0, 1.0);
  const Eigen::Matrix<double, 6, 1> t = pivotJacobian(arm, setup.start_pose, setup.tip_T_pivot) * qd;
  const double linear = std::hypot(t[0], t[1]), omega = t[5];
  const double half_pi = 0.5 * kPi;
  double ramp = 0.0;
  if (std::isfinite(s.max_linear_acceleration)) ramp = std::max(ramp, half_pi * linear / s.max_linear_acceleration);
  if (std::isfinite(s.max_angular_acceleration)) ramp = std::max(ramp, half_pi * std::abs(omega) / s.max_angular_acceleration);
  for (std::size_t i = 0; i < s.joint_accelerations.size(); ++i)
    ramp = std::max(ramp, half_pi * std::abs(qd[static_cast<Eigen::Index>(i)]) / s.joint_accelerations[i]);
  if (std::isfinite(s.max_grip_torque)) {
    // The gripped tool turns with the gripper: about the accelerating pivot it needs
    // J alpha + m r (a . r_perp), i.e. the ramp rate times J omega_z + m r (v . r_perp).
    const double r = setup.tool_radius;
    const double v_perp = -std::sin(theta) * t[0] + std::cos(theta) * t[1];
    const double j = setup.tool_inertia + setup.tool_mass * r * r;
    ramp = std::max(ramp, half_pi * std::abs(j * omega + setup.tool_mass * r * v_perp) / s.max_grip_torque);
  }
  return ramp;
}

Eigen::VectorXd restAfterStop(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity,
                              const std::vector<double>& accelerations) {
  Eigen::VectorXd rest = position;
  for (std::size_t i = 0; i < accelerations.size() && static_cast<Eigen::Index>(i) < rest.size(); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    rest[k] += velocity[k] * std::abs(velocity[k]) / (2.0 * accelerations[i]);
  }
  return rest;
}

Stage1Check checkStage1(const ArmKinematics& arm, const Stage1Setup& setup, double theta, double theta_dot0) {
  const Stage1Settings& s = setup.stage1;
  s.validate(arm.dof());
  if (setup.start_pose.size() != arm.dof()) fail("the start pose has " + formatNumber(setup.start_pose.size()) + " joints");
  if (!std::isfinite(theta) || !std::isfinite(theta_dot0)) fail("theta and theta_dot_0 must be finite");
  if (!(setup.tool_radius > 0.0) || !(setup.tool_mass >= 0.0) || !(setup.tool_inertia >= 0.0))
    fail("the tool radius must be > 0, its mass and inertia >= 0");
  if (s.law == Stage1Law::kEq7 && !(s.max_grip_torque < std::numeric_limits<double>::infinity()) &&
      !std::isfinite(s.max_linear_acceleration) && s.joint_accelerations.empty())
    fail("law kEq7 needs a ramp limit (joint accelerations, grip torque or pivot acceleration)");

  Stage1Check check;
  Stage1Profile profile;
  profile.ramp_time = stage1RampTime(arm, setup, theta, theta_dot0);
  profile.cruise_time = s.cruise_time;
  check.ramp_time = profile.ramp_time;

  Eigen::VectorXd q = setup.start_pose;
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(arm.dof());
  const double end = profile.stopTime();
  // Steps of at most time_step, ending exactly at the stop command.
  const int steps = std::max(1, static_cast<int>(std::ceil(end / s.time_step)));
  const double dt = end / steps;
  for (int k = 0; k <= steps; ++k) {
    const double ramp_scale = profile.scaleAt(k * dt);
    if (ramp_scale <= 0.0) continue;
    double scale = 1.0;
    qd = stage1JointVelocities(arm, q, setup, theta, theta_dot0, ramp_scale, &scale);
    check.min_scale = std::min(check.min_scale, scale);
    if (scale < s.min_twist_scale - 1e-9) {
      bindingJoint(arm, q, rawJointVelocities(arm, q, setup, theta, theta_dot0, ramp_scale), s, &check);
      return check;
    }
    if (k < steps) {
      // The pivot point's whole speed (along the tool too, with law kEq7) uses up the room.
      check.travel += (pivotJacobian(arm, q, setup.tip_T_pivot).topRows<3>() * qd).norm() * dt;
      q += qd * dt;
    }
  }
  check.peak_velocity = qd;
  check.stop_pose = q;
  if (check.travel > s.max_distance) {
    check.limit = Stage1Limit::kTravel;
    return check;
  }
  // The same split the executor measures from joint states (execution/algorithm1.h).
  const PivotMotionShares shares = motionShares(arm, q, qd, setup.tip_T_pivot, theta, setup.couplingLength());
  check.delivered = shares.across + shares.turn;
  if (check.delivered != 0.0) {
    check.turn_share = shares.turn / check.delivered;
    check.along_share = shares.along / check.delivered;
  }
  if (std::abs(check.delivered - theta_dot0) > s.max_tracking_error * std::abs(theta_dot0) + 1e-9) {
    check.limit = Stage1Limit::kTracking;
    return check;
  }
  // Stage 2: every joint decelerates at its limit; the stop must stay inside the position limits
  // and be quick enough for Eq. 7.
  int slowest = -1;
  const Eigen::VectorXd rest = restAfterStop(q, qd, s.joint_accelerations);
  for (std::size_t i = 0; i < s.joint_accelerations.size(); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    const double a = s.joint_accelerations[i];
    if (std::abs(qd[k]) / a > check.stop_time) {
      check.stop_time = std::abs(qd[k]) / a;
      slowest = static_cast<int>(i);
    }
    const JointLimits& l = arm.limits()[i];
    if (rest[k] > l.upper || rest[k] < l.lower) {
      check.limit = Stage1Limit::kJointPosition;
      check.joint = static_cast<int>(i);
      return check;
    }
  }
  if (check.stop_time > s.max_stop_time) {
    check.limit = Stage1Limit::kStopTime;
    check.joint = slowest;
    return check;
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
  p.rotation_fraction = setup.stage1.rotation_fraction;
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

EnvelopePoint bestInitialVelocity(const ArmKinematics& arm, const Stage1Setup& setup, double theta, int direction,
                                  const std::vector<double>& fractions, double cap, double resolution) {
  if (fractions.empty()) return maxInitialVelocity(arm, setup, theta, direction, cap, resolution);
  EnvelopePoint best;
  best.max_velocity = -1.0;
  Stage1Setup trial = setup;
  for (double f : fractions) {
    trial.stage1.rotation_fraction = f;
    const EnvelopePoint p = maxInitialVelocity(arm, trial, theta, direction, cap, resolution);
    if (p.max_velocity > best.max_velocity) best = p;
  }
  return best;
}

VelocityEnvelope computeVelocityEnvelope(const ArmKinematics& arm, const Stage1Setup& setup,
                                         const std::vector<double>& angles, double cap,
                                         std::vector<EnvelopePoint>* points, const std::vector<double>& fractions) {
  std::vector<double> pos, neg, f_pos, f_neg, b_pos, b_neg, turn_pos, turn_neg, along_pos, along_neg, ramp_pos, ramp_neg;
  if (points) points->clear();
  // An unlimited stop (no joint accelerations) or a zero speed: instantaneous.
  auto deceleration = [](const EnvelopePoint& p) {
    return p.at_limit.stop_time > 0.0 && p.max_velocity > 0.0 ? p.max_velocity / p.at_limit.stop_time
                                                               : std::numeric_limits<double>::infinity();
  };
  // No ramp (unlimited accelerations) or a zero speed: 0, the grip taken to hold.
  auto ramp = [](const EnvelopePoint& p) {
    return p.at_limit.ramp_time > 0.0 && p.max_velocity > 0.0 ? p.max_velocity / p.at_limit.ramp_time : 0.0;
  };
  for (double theta : angles) {
    const EnvelopePoint up = bestInitialVelocity(arm, setup, theta, 1, fractions, cap);
    const EnvelopePoint down = bestInitialVelocity(arm, setup, theta, -1, fractions, cap);
    pos.push_back(up.max_velocity);
    neg.push_back(down.max_velocity);
    f_pos.push_back(up.rotation_fraction);
    f_neg.push_back(down.rotation_fraction);
    b_pos.push_back(deceleration(up));
    b_neg.push_back(deceleration(down));
    turn_pos.push_back(up.at_limit.turn_share);
    turn_neg.push_back(down.at_limit.turn_share);
    along_pos.push_back(up.at_limit.along_share);
    along_neg.push_back(down.at_limit.along_share);
    ramp_pos.push_back(ramp(up));
    ramp_neg.push_back(ramp(down));
    if (points) {
      points->push_back(up);
      points->push_back(down);
    }
  }
  VelocityEnvelope envelope(angles, pos, neg);
  if (!fractions.empty()) envelope.setRotationFractions(f_pos, f_neg);
  envelope.setStopDecelerations(b_pos, b_neg);
  envelope.setStopShares(turn_pos, turn_neg, along_pos, along_neg);
  envelope.setRampAccelerations(ramp_pos, ramp_neg);
  return envelope;
}

Eigen::Vector3d pivotAxis(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::Isometry3d& tip_T_pivot) {
  return (arm.forward(q) * tip_T_pivot).linear().col(2);
}

}  // namespace baxter_pivoting
