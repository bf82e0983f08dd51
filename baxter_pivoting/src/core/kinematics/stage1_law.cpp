// Stage 1's law: the joint velocities the executor commands, and the ramp time (see stage1_law.h).
#include "baxter_pivoting/kinematics/stage1_law.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/execution/stage1_profile.h"
#include "baxter_pivoting/util/format.h"
#include "stage1_law_detail.h"

namespace baxter_pivoting {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("velocity envelope: " + what); }

constexpr double kPi = 3.14159265358979323846;

}  // namespace

using namespace stage1_law_detail;

double Stage1Setup::couplingLength() const {
  ToolParameters tool;
  tool.radius = tool_radius;
  tool.mass = tool_mass;
  tool.inertia = tool_inertia;
  return baxter_pivoting::couplingLength(tool, coupling);
}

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

Eigen::Matrix<double, 6, 1> tipTwistForPivotVelocity(const Eigen::Isometry3d& base_T_tip, const Eigen::Isometry3d& tip_T_pivot,
                                                     const PivotPointVelocity& velocity, double scale) {
  const Eigen::Isometry3d base_T_pivot = base_T_tip * tip_T_pivot;
  const Eigen::Matrix3d& base_R_pivot = base_T_pivot.linear();
  const Eigen::Vector3d w = scale * (base_R_pivot * Eigen::Vector3d(0.0, 0.0, velocity.omega_z));
  const Eigen::Vector3d v_pivot = scale * (base_R_pivot * Eigen::Vector3d(velocity.v_x, velocity.v_y, 0.0));
  // A rigid body's point velocities: v_tip = v_pivot + w x (p_tip - p_pivot).
  Eigen::Matrix<double, 6, 1> twist;
  twist.head<3>() = v_pivot + w.cross(base_T_tip.translation() - base_T_pivot.translation());
  twist.tail<3>() = w;
  return twist;
}

namespace stage1_law_detail {

Eigen::Matrix<double, 6, Eigen::Dynamic> pivotJacobian(const ArmKinematics& arm, const Eigen::VectorXd& q,
                                                       const Eigen::Isometry3d& tip_T_pivot) {
  const Eigen::Matrix3d pivot_R_base = (arm.forward(q) * tip_T_pivot).linear().transpose();
  Eigen::Matrix<double, 6, Eigen::Dynamic> j = arm.jacobianAt(q, tip_T_pivot);
  j.topRows<3>() = pivot_R_base * j.topRows<3>();
  j.bottomRows<3>() = pivot_R_base * j.bottomRows<3>();
  return j;
}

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

}  // namespace stage1_law_detail

namespace {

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

}  // namespace

namespace stage1_law_detail {

Eigen::VectorXd rawJointVelocities(const ArmKinematics& arm, const Eigen::VectorXd& q, const Stage1Setup& setup,
                                   double theta, double theta_dot0, double ramp_scale) {
  const Stage1Settings& s = setup.stage1;
  if (s.law == Stage1Law::kEq7) return eq7JointVelocities(arm, q, setup, theta, ramp_scale * theta_dot0);
  const PivotPointVelocity v = stage1Velocity(theta_dot0, theta, setup.couplingLength(), s.rotation_fraction);
  const Eigen::Matrix<double, 6, 1> twist = tipTwistForPivotVelocity(arm.forward(q), setup.tip_T_pivot, v, ramp_scale);
  // ArmKinematics::twistToJointVelocities's damped least squares, before its scaling (which
  // limitScale applies with the binding joint known).
  const Eigen::Matrix<double, 6, Eigen::Dynamic> jac = arm.jacobian(q);
  Eigen::Matrix<double, 6, 6> jjt = jac * jac.transpose();
  jjt.diagonal().array() += s.damping * s.damping;
  return jac.transpose() * jjt.ldlt().solve(twist);
}

}  // namespace stage1_law_detail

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

Eigen::Vector3d pivotAxis(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::Isometry3d& tip_T_pivot) {
  return (arm.forward(q) * tip_T_pivot).linear().col(2);
}

}  // namespace baxter_pivoting
