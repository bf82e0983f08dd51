// The simulated tool's true rotation (see sim_tool.h).
#include "baxter_pivoting/sim/sim_tool.h"
#include "baxter_pivoting/util/format.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace baxter_pivoting {

PivotMotion PivotMotionTracker::update(const Eigen::Isometry3d& base_T_pivot, const Eigen::Matrix<double, 6, 1>& twist,
                                       double dt, const Eigen::Vector3d& gravity_in_base) {
  PivotMotion motion;
  const Eigen::Matrix3d pivot_R_base = base_T_pivot.linear().transpose();
  if (primed_ && dt > 0.0) {
    const Eigen::Matrix<double, 6, 1> accel = (twist - last_twist_) / dt;
    motion.linear_acceleration = pivot_R_base * accel.head<3>();
    motion.angular_acceleration = pivot_R_base * accel.tail<3>();
  }
  motion.gravity = pivot_R_base * gravity_in_base;
  last_twist_ = twist;
  primed_ = true;
  return motion;
}

SimTool::SimTool(const ToolParameters& tool, const FrictionParameters<double>& friction, InertialCoupling coupling,
                 double theta0, const IntegrationOptions& options)
    : coupling_(coupling), options_(options) {
  model_.tool = tool;
  model_.friction = friction;
  model_.validate();
  setAngle(theta0);
}

void SimTool::setAngle(double theta) {
  if (!std::isfinite(theta)) throw std::invalid_argument("tool angle must be finite (got " + formatNumber(theta) + ")");
  state_.theta = theta;
  state_.omega = 0.0;
  at_rest_ = true;
}

std::string SimTool::regrasp(double shift) {
  if (!std::isfinite(shift)) return "shift must be finite (got " + formatNumber(shift) + ")";
  const double radius = model_.tool.radius + shift;
  if (!(radius > 0.0))
    return "r would be " + formatNumber(radius) + " m: the grip must stay short of the centre of mass (r > 0)";
  // A tool turning in the fingers cannot be re-gripped without deciding where it stops.
  if (!at_rest_ || state_.omega != 0.0)
    return "the tool is turning in the grip (" + formatNumber(state_.omega) + " rad/s): regrasp it at rest";
  model_.tool.radius = radius;
  return "";
}

double SimTool::inertialTorque(double theta, const PivotMotion& motion) const {
  const Eigen::Vector3d& a = motion.linear_acceleration;
  return baxter_pivoting::inertialTorque(model_.tool, coupling_, theta, a.x(), a.y(), motion.angular_acceleration.z());
}

void SimTool::step(double dt, double d, const PivotMotion& motion) {
  model_.gravity = InPlaneGravity::fromPivotFrame(motion.gravity.x(), motion.gravity.y());
  // Rounding can put |g_p| a hair above 9.81 when the plane is vertical.
  if (std::abs(model_.gravity.g_p) > 9.81) model_.gravity.g_p = std::copysign(9.81, model_.gravity.g_p);
  at_rest_ = advance(model_, state_, dt, d, inertialTorque(state_.theta, motion), options_);
}

}  // namespace baxter_pivoting
