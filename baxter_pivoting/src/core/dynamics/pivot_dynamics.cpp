// Non-template parts of the pivot model: input validation and Eq. 7.
#include "baxter_pivoting/dynamics/pivot_dynamics.h"

namespace baxter_pivoting {

using validation::requirePositive;

void ToolParameters::validate() const {
  requirePositive(inertia, "tool inertia I");
  requirePositive(mass, "tool mass m");
  requirePositive(radius, "tool radius r");
  requirePositive(d0, "contact distance d0");
}

void validatePivotInputs(double theta0, double omega0, double d) {
  detail::requireFinite(theta0, "initial angle theta0");
  detail::requireFinite(omega0, "initial angular velocity");
  requirePositive(d, "finger distance d");
}

const char* toString(PivotOutcome outcome) {
  switch (outcome) {
    case PivotOutcome::kHeld: return "held";
    case PivotOutcome::kSlipsBack: return "slips back";
    case PivotOutcome::kNotHeld: return "not held (fingers open past d0)";
    case PivotOutcome::kTimeout: return "still moving at the time limit";
  }
  return "unknown";
}

double angularVelocityFromGripper(double v_x, double v_y, double omega_gripper, double theta, double r) {
  requirePositive(r, "tool radius r");
  // The centre of mass keeps v_com = v_pivot + omega_g z x r_vec; relative to the stopped gripper
  // that is a rotation about the pivot at v_com . r_perp / r = v_pivot . r_perp / r + omega_g.
  return (-std::sin(theta) * v_x + std::cos(theta) * v_y) / r + omega_gripper;
}

PivotMotionShares pivotMotionShares(double v_x, double v_y, double omega_gripper, double theta, double r) {
  PivotMotionShares out;
  // across + turn is angularVelocityFromGripper's sum, split into its two terms.
  out.turn = omega_gripper;
  out.across = angularVelocityFromGripper(v_x, v_y, 0.0, theta, r);
  out.along = (std::cos(theta) * v_x + std::sin(theta) * v_y) / r;
  return out;
}

void gripperVelocityForAngularVelocity(double omega, double omega_gripper, double theta, double r,
                                       double* v_x, double* v_y) {
  requirePositive(r, "tool radius r");
  const double speed = (omega - omega_gripper) * r;
  *v_x = -std::sin(theta) * speed;
  *v_y = std::cos(theta) * speed;
}

}  // namespace baxter_pivoting
