// The pivot model of Cruciani & Smith, Eq. 1-5: a tool turning about the finger contact point
// under gravity, viscous and Coulomb friction, with the normal force given by the finger squeeze
// (linear deformation model, Eq. 3).
//
// One model, one place: the planner, the friction estimator and the simulated Baxter all call the
// functions here. Everything is templated on the scalar type T so that Ceres can differentiate a
// predicted final angle with respect to mu and xi (T = ceres::Jet); commanded quantities (finger
// distance, gravity) are plain doubles.
//
// Angle convention (design.md): theta is the tool's rotation about the pivot axis (z = the
// finger-closing axis), theta = 0 along the gripper's approach axis (pivot-frame x).
#pragma once

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {

namespace detail {
// The double value of a scalar: itself, or the value part of a ceres::Jet (member `a`).
inline double value(double x) { return x; }
template <typename T>
auto value(const T& x) -> decltype(double(x.a)) { return x.a; }

// The name becomes a std::string only on failure: this runs for every simulated pivot.
inline void requireFinite(double x, const char* name) {
  if (!std::isfinite(x)) validation::requireFinite(x, name);
}
}  // namespace detail

/// Lets the scalar type be deduced from the model alone, so that plain double arguments
/// (literals, NAN) work with any T.
template <typename T>
struct NonDeducedWrapper { using type = T; };
template <typename T>
using NonDeduced = typename NonDeducedWrapper<T>::type;

/// Geometry and mass of the held tool (paper Table I defaults).
struct ToolParameters {
  double inertia = 0.000057248;  ///< I, about the centre of mass, kg m^2
  double mass = 0.024;           ///< m, kg
  double radius = 0.084;         ///< r, pivot to centre of mass, m
  double d0 = 0.0189;            ///< finger distance at first contact (zero squeeze), m

  /// J = I + m r^2, the inertia about the pivot.
  double pivotInertia() const { return inertia + mass * radius * radius; }
  /// Throws std::invalid_argument naming the first bad value.
  void validate() const;
};

/// Friction at the pivot (Eq. 4) and the static limit used while the tool is at rest (Eq. 1, 3).
template <typename T>
struct FrictionParameters {
  T mu = T(0.00568);  ///< viscous coefficient, N m s / rad
  T xi = T(11.976);   ///< Coulomb coefficient times finger stiffness, N (torque per metre squeeze)
  T gamma = T(11.976);  ///< static coefficient times stiffness: holding torque = gamma (d0 - d)

  /// mu and xi with the static coefficient equal to xi (the default).
  static FrictionParameters make(const T& mu, const T& xi) { return {mu, xi, xi}; }
  static FrictionParameters make(const T& mu, const T& xi, const T& gamma) { return {mu, xi, gamma}; }
  /// The configuration's convention for the static coefficient: a configured value <= 0 (the
  /// default 0) means "equal to xi" (tool/static_friction, sim true_friction/static).
  static FrictionParameters withStaticOrXi(const T& mu, const T& xi, double static_coefficient) {
    return {mu, xi, static_coefficient > 0.0 ? T(static_coefficient) : xi};
  }
  void validate() const {
    detail::requireFinite(detail::value(mu), "mu");
    detail::requireFinite(detail::value(xi), "xi");
    detail::requireFinite(detail::value(gamma), "static friction coefficient");
    if (detail::value(mu) < 0) throw std::invalid_argument("mu must be >= 0 (got " + formatNumber(detail::value(mu)) + ")");
    if (detail::value(xi) < 0) throw std::invalid_argument("xi must be >= 0 (got " + formatNumber(detail::value(xi)) + ")");
    if (detail::value(gamma) < 0) throw std::invalid_argument("static friction coefficient must be >= 0 (got " + formatNumber(detail::value(gamma)) + ")");
  }
};

/// Gravity in the plane of rotation. Eq. 5 is `direction == 0`: gravity along theta = 0 with
/// signed magnitude g_p (g_p = -9.81: the tool hangs at theta = 0; g_p = 0: horizontal plane).
/// In general the gravity vector in the pivot frame is -g_p (cos direction, sin direction) and
/// the torque about the pivot is m r g_p sin(theta - direction).
struct InPlaneGravity {
  double g_p = 0.0;        ///< m/s^2, in [-9.81, 9.81] for Earth gravity
  double direction = 0.0;  ///< rad, angle in the pivot frame of the axis g_p is measured along

  /// From the gravity vector's components in the pivot frame's x-y plane (m/s^2).
  static InPlaneGravity fromPivotFrame(double g_x, double g_y) {
    const double norm = std::hypot(g_x, g_y);
    if (norm == 0.0) return {0.0, 0.0};
    return {-norm, std::atan2(g_y, g_x)};
  }
  void validate() const {
    detail::requireFinite(g_p, "in-plane gravity g_p");
    detail::requireFinite(direction, "in-plane gravity direction");
    if (std::abs(g_p) > 9.81 + 1e-6) throw std::invalid_argument("in-plane gravity |g_p| must be <= 9.81 m/s^2 (got " + formatNumber(g_p) + ")");
  }
  bool isZero() const { return g_p == 0.0; }
};

/// How the tool ended its free rotation.
enum class PivotOutcome {
  kHeld,       ///< stopped, and static friction holds it against gravity
  kSlipsBack,  ///< stopped, but gravity exceeds the holding torque: it would slide back
  kNotHeld,    ///< d >= d0: the fingers do not touch the tool, nothing stops it
  kTimeout,    ///< still moving at the time limit (e.g. swinging under gravity)
};
const char* toString(PivotOutcome outcome);

/// The tool's rotation relative to the gripper.
template <typename T>
struct PivotState {
  T theta = T(0);  ///< rad
  T omega = T(0);  ///< rad/s
};

/// One sample of a trajectory, for plots and energy checks.
struct TrajectorySample {
  double t, theta, omega;
};

/// Numeric integration settings shared by `simulate` and `advance`.
struct IntegrationOptions {
  double max_step = 5e-3;         ///< s, largest RK4 step
  double relative_step = 0.1;     ///< the step is also at most this fraction of J / mu
  double karnopp_epsilon = 1e-6;  ///< rad/s: |omega| <= eps counts as at rest (Karnopp band)
  double max_time = 10.0;         ///< s, give up (kTimeout) after this long
  bool use_closed_form = true;    ///< horizontal plane: use the exact closed form
  bool record_trajectory = false;
};

/// What a pivot after release ends in.
template <typename T>
struct RotationResult {
  T final_angle = T(0);  ///< rad, where the tool first stops (meaningless for kNotHeld/kTimeout)
  T stop_time = T(0);    ///< s after release
  PivotOutcome outcome = PivotOutcome::kHeld;
  std::vector<TrajectorySample> trajectory;  ///< when requested
};

/// The model's right-hand side. Every function validates nothing: `simulate` and `PivotStepper`
/// validate once at their entry.
template <typename T>
struct PivotModel {
  ToolParameters tool;
  FrictionParameters<T> friction;
  InPlaneGravity gravity;

  void validate() const {
    tool.validate();
    friction.validate();
    gravity.validate();
  }
  /// Finger squeeze d0 - d, clamped at 0 (no contact).
  double squeeze(double d) const { return d < tool.d0 ? tool.d0 - d : 0.0; }
  /// m r g_p sin(theta - direction): the gravity torque about the pivot.
  T gravityTorque(const T& theta) const {
    using std::sin;
    return T(tool.mass * tool.radius * gravity.g_p) * sin(theta - T(gravity.direction));
  }
  /// Coulomb torque magnitude while sliding, xi (d0 - d) (Eq. 4).
  T coulombTorque(double d) const { return friction.xi * T(squeeze(d)); }
  /// Largest torque static friction can hold, gamma (d0 - d) (Eq. 1 with Eq. 3).
  T holdingTorque(double d) const { return friction.gamma * T(squeeze(d)); }
  /// Angular acceleration while sliding in direction `sign` (+1 or -1), Eq. 5 with Eq. 4.
  /// No contact (d >= d0) means no friction of either kind.
  T slidingAcceleration(const T& theta, const T& omega, double d, double sign, const T& external) const {
    const T torque = gravityTorque(theta) + external;
    if (squeeze(d) <= 0.0) return torque / T(tool.pivotInertia());
    return (torque - friction.mu * omega - T(sign) * coulombTorque(d)) / T(tool.pivotInertia());
  }
};

/// Throws std::invalid_argument naming the bad input.
void validatePivotInputs(double theta0, double omega0, double d);

/// Closed-form final angle for the horizontal plane (paper Eq. 5 with g_p = 0), any sign of omega0:
///   theta_f - theta_0 = (J/mu) [omega0 - (c/mu) ln(1 + mu omega0 / c)],  c = xi (d0 - d),
/// evaluated stably as mu -> 0 (limit J omega0^2 / (2c)). Requires d < d0 and c > 0.
template <typename T>
RotationResult<T> closedFormPivot(const PivotModel<T>& model, const NonDeduced<T>& theta0, const NonDeduced<T>& omega0, double d);

/// The stepping interface for a simulator: advances `state` by `dt` with finger distance `d` and
/// an external torque (e.g. the inertial torque of the pivot's own acceleration), handling the
/// stick-slip switch (Karnopp band) and locating every stop inside the step as an event.
/// Returns true when the tool is at rest (stuck) at the end of the step.
template <typename T>
bool advance(const PivotModel<T>& model, PivotState<T>& state, double dt, double d, const NonDeduced<T>& external,
             const IntegrationOptions& options = {});

/// Free rotation after release (stage 3): from theta0 with angular velocity omega0 at constant
/// finger distance d until the tool first stops (the stop located as the zero crossing of omega),
/// then whether static friction holds it. Throws std::invalid_argument on bad input.
template <typename T>
RotationResult<T> simulate(const PivotModel<T>& model, const NonDeduced<T>& theta0, const NonDeduced<T>& omega0, double d,
                        const IntegrationOptions& options = {});

/// Eq. 7 generalised: the tool's angular velocity relative to the gripper right after the gripper
/// stops instantly, from the pivot point's velocity (v_x, v_y) in the pivot frame and the gripper's
/// angular velocity about the pivot axis: omega = v . r_perp / r + omega_gripper,
/// r_perp = (-sin theta, cos theta).
double angularVelocityFromGripper(double v_x, double v_y, double omega_gripper, double theta, double r);

/// Where that angular velocity comes from, each in rad/s: `across` (v . r_perp / r, the pivot
/// point's motion across the tool) plus `turn` (omega_gripper) is angularVelocityFromGripper;
/// `along` (v . r_hat / r) is the pivot point's motion along the tool, which hands the tool nothing
/// on an instantaneous stop but whose deceleration pushes it during a finite one
/// (dynamics/release_model.h StopProfile::along_share).
struct PivotMotionShares {
  double across = 0.0;
  double along = 0.0;
  double turn = 0.0;
};
PivotMotionShares pivotMotionShares(double v_x, double v_y, double omega_gripper, double theta, double r);

/// Eq. 7 backwards: the pivot-point velocity (along r_perp) that gives `omega` on an instantaneous
/// stop, when the gripper itself turns at `omega_gripper` about the pivot axis.
void gripperVelocityForAngularVelocity(double omega, double omega_gripper, double theta, double r,
                                       double* v_x, double* v_y);

}  // namespace baxter_pivoting

#include "baxter_pivoting/dynamics/impl/pivot_dynamics_impl.h"
