// The grip torque along a joint move (see grip_torque.h).
#include "baxter_pivoting/execution/grip_torque.h"

#include <algorithm>
#include <cmath>

#include "reach_internal.h"

namespace baxter_pivoting {

using reach_internal::fail;
using reach_internal::toEigen;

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

}  // namespace baxter_pivoting
