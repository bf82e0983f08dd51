// The "true" tool of the simulated world: its rotation relative to the gripper about the pivot
// axis, driven through the dynamics core's stepping interface (pivot_dynamics.h, advance()) with
// the finger distance of the moment and, as external torque, the inertial torque of the pivot's own
// motion:
//   J (theta_dd + psi_dd) = tau_gravity + tau_friction - c (r_hat x a_P)_z
// a_P the pivot point's acceleration in the pivot frame, psi_dd the gripper's angular acceleration
// about the pivot axis. The coupling c decides how much of the pivot's velocity an instantaneous
// stop hands to the tool (InertialCoupling, dynamics/release_model.h: rigid body c = m r, the
// physics; eq7 c = J / r, the paper's Eq. 7).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/dynamics/release_model.h"

namespace baxter_pivoting {

/// Acceleration of the pivot frame and gravity, expressed in the pivot frame.
struct PivotMotion {
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();   ///< a_P, m/s^2
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< rad/s^2
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);          ///< m/s^2
};

/// Finite differences of the pivot frame's twist between physics steps (the integrator's joint
/// velocities are piecewise linear, so the telescoping sum of a_P dt is exactly the velocity change:
/// an abrupt stop hands over its whole impulse).
class PivotMotionTracker {
 public:
  /// base_T_pivot and its twist [v; w] in the base frame after a step of length dt.
  PivotMotion update(const Eigen::Isometry3d& base_T_pivot, const Eigen::Matrix<double, 6, 1>& twist, double dt,
                     const Eigen::Vector3d& gravity_in_base = Eigen::Vector3d(0, 0, -9.81));
  void reset() { primed_ = false; }

 private:
  Eigen::Matrix<double, 6, 1> last_twist_ = Eigen::Matrix<double, 6, 1>::Zero();
  bool primed_ = false;
};

class SimTool {
 public:
  /// Throws std::invalid_argument on invalid tool or friction parameters.
  SimTool(const ToolParameters& tool, const FrictionParameters<double>& friction, InertialCoupling coupling,
          double theta0, const IntegrationOptions& options = {});

  /// One physics step of length dt with finger distance d (m) and the pivot frame's motion.
  void step(double dt, double d, const PivotMotion& motion);

  /// The external torque of the pivot's motion at angle theta (N m).
  double inertialTorque(double theta, const PivotMotion& motion) const;

  double theta() const { return state_.theta; }
  double omega() const { return state_.omega; }
  bool atRest() const { return at_rest_; }
  /// Test hook: put the tool at `theta`, at rest. Throws std::invalid_argument when not finite.
  void setAngle(double theta);
  /// Test hook: the grip moves `shift` m along the tool away from the centre of mass (r += shift;
  /// J = I + m r^2 and the coupling follow), the angle kept. Returns why it is refused (nothing
  /// changes), empty when done: a non-finite shift, r + shift <= 0, or a tool not at rest.
  std::string regrasp(double shift);
  const PivotModel<double>& model() const { return model_; }
  /// c of the inertial torque (J / couplingLength).
  double coupling() const { return model_.tool.pivotInertia() / couplingLength(model_.tool, coupling_); }
  InertialCoupling couplingKind() const { return coupling_; }

 private:
  PivotModel<double> model_;
  InertialCoupling coupling_;
  IntegrationOptions options_;
  PivotState<double> state_;
  bool at_rest_ = true;
};

}  // namespace baxter_pivoting
