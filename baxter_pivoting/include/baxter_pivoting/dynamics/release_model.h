// Stage 2 as an arm performs it: how the gripper's motion becomes the released tool's rotation.
//
// The paper's Eq. 7 assumes the gripper stops instantly and hands the tool omega = v . r_perp / r
// (+ the gripper's own rotation). Two things differ on a real arm, and the simulated world does both:
// - the coupling: a rigid body pinned at the pivot keeps its angular momentum about the pivot, so
//   an instantaneous stop gives omega = v . r_perp / L + omega_g with the lever L = J / (m r), which
//   is longer than r (L = r only when I = 0). Eq. 7's L = r is the paper's approximation
//   (`InertialCoupling::kEq7`, kept for the faithful reproduction).
// - the stop takes time: the joints decelerate at their acceleration limits (~16 ms for Baxter's
//   wrist flick), and during it friction already acts on the tool while the gripper's inertial
//   torque speeds it up. `simulateRelease` integrates that phase with `advance()` (the stepping
//   interface the simulator uses) and then the free rotation with `simulate()`.
//
// Both models are written once here and used by the planner, the friction estimator, the
// executor's stage-1 law and the simulated world (sim/sim_tool.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"

namespace baxter_pivoting {

/// How the pivot point's acceleration couples into the tool's rotation.
enum class InertialCoupling {
  /// A rigid body pinned at the pivot: inertial torque m r (r_hat x a_P) -- the physics.
  kRigidBody,
  /// The paper's Eq. 7: inertial torque (J / r) (r_hat x a_P), so that an instantaneous stop gives
  /// exactly omega = v . r_perp / r (the centre of mass keeps its velocity).
  kEq7,
};

/// "rigid_body" or "eq7"; throws std::invalid_argument naming `what` and the accepted values.
InertialCoupling parseInertialCoupling(const std::string& name, const std::string& what);
const char* toString(InertialCoupling coupling);

/// The lever L of the coupling: an instantaneous stop gives omega = v . r_perp / L + omega_g.
/// kEq7: L = r; kRigidBody: L = J / (m r). This is the length the executor's stage-1 law divides
/// by (in angularVelocityFromGripper / gripperVelocityForAngularVelocity).
double couplingLength(const ToolParameters& tool, InertialCoupling coupling);

/// The tool's torque about the pivot from the pivot frame's own acceleration (the frame is not
/// inertial): -c (r_hat x a_P)_z - J alpha_z, c = J / L, at tool angle theta, with the pivot
/// point's acceleration (a_x, a_y) and the gripper's angular acceleration alpha_z about the pivot
/// axis, all in the pivot frame.
template <typename T>
T inertialTorque(const ToolParameters& tool, InertialCoupling coupling, const T& theta, double a_x, double a_y,
                 double alpha_z) {
  using std::cos;
  using std::sin;
  const double j = tool.pivotInertia();
  const double c = j / couplingLength(tool, coupling);
  return T(-c) * (cos(theta) * T(a_y) - sin(theta) * T(a_x)) - T(j * alpha_z);
}

/// The gripper's stop in stage 2: its Eq.-7-equivalent velocity v . r_perp / L + omega_g falls
/// linearly from theta_dot_0 to 0 at `deceleration`, every part of the gripper's motion in
/// proportion. Stage 1 makes theta_dot_0 from two parts, the pivot point's motion across the tool
/// (v . r_perp / L) and the gripper's own turn (omega_g, `turn_share` of theta_dot_0); the pivot
/// point may also move along the tool (v . r_hat / L, `along_share` of theta_dot_0), which an
/// instantaneous stop ignores but whose deceleration pushes the turning tool by -sin(theta -
/// theta0) (against an upward turn, with a downward one). Both shares 0: the whole velocity across
/// the tool (the release model before the split, and the paper's stage-1 direction).
struct StopProfile {
  /// rad/s^2 of the equivalent angular velocity; infinity: instantaneous (the paper's Eq. 7).
  double deceleration = std::numeric_limits<double>::infinity();
  /// s, the largest integration step inside the stop.
  double max_step = 4e-3;
  /// Of theta_dot_0 (signed fractions, same sign as theta_dot_0 when positive): the gripper's turn
  /// and the pivot point's motion along the tool at the stop command (kinematics/velocity_envelope.h
  /// tabulates them per angle and direction; the executor measures them).
  double turn_share = 0.0;
  double along_share = 0.0;
  /// m/s the finger separation opens at before the stop (0: the tool held until the stop begins).
  /// While the arm still cruises the pivot point's path curves (its velocity is held in the pivot
  /// frame, which turns with the gripper), and the inertial torque of that curve slips the tool as
  /// soon as the opening fingers hold less than it (cruiseFactor).
  double opening_speed = 0.0;
  /// Stage 1's ramp before all this: rad/s^2 of the equivalent velocity, theta_dot_0 over the ramp
  /// time of the executor's cosine ramp (kinematics/velocity_envelope.h tabulates it; the executor
  /// reports it), and the finger separation that grips the tool meanwhile (m). The ramp's inertial
  /// torque peaks at (pi/2) J ramp_acceleration; where the grip holds less (gamma (d0 - grip)), the
  /// tool slips back before the release (slipDuringRamp). 0: the grip taken to hold (the paper's
  /// stage 1, and observations from clients that do not report it).
  double ramp_acceleration = 0.0;
  double grip_distance = 0.0;
  /// rad, the tool's angle relative to the gripper as measured in the cruise, before the fingers
  /// open (the executor's camera rides with the gripper): where it is finite the release starts
  /// from it, whatever stage 1 did, and the ramp is not modelled. NaN: not measured.
  double release_angle = std::numeric_limits<double>::quiet_NaN();

  static StopProfile instantaneous() { return {}; }
  static StopProfile finite(double deceleration, double turn_share = 0.0, double along_share = 0.0,
                            double opening_speed = 0.0) {
    StopProfile s;
    s.deceleration = deceleration;
    s.turn_share = turn_share;
    s.along_share = along_share;
    s.opening_speed = opening_speed;
    return s;
  }
  /// This profile with stage 1's ramp (ramp_acceleration, grip_distance).
  StopProfile withRamp(double acceleration, double grip) const {
    StopProfile s = *this;
    s.ramp_acceleration = acceleration;
    s.grip_distance = grip;
    return s;
  }
  bool hasRamp() const { return ramp_acceleration > 0.0 && grip_distance > 0.0; }
  bool isInstantaneous() const { return !(deceleration < std::numeric_limits<double>::infinity()); }
  /// s the stop takes from theta_dot_0 (0 when instantaneous).
  double duration(double theta_dot0) const { return isInstantaneous() ? 0.0 : std::abs(theta_dot0) / deceleration; }
  /// The stop's push at tool angle theta (relative to the gripper), as a fraction of J beta
  /// sgn(theta_dot_0), the tool having been at rest relative to the gripper at theta0 and the gripper
  /// having turned by `turned` since the stop began (turnedAt). The pivot point decelerates along
  /// the direction it moved in when the stop began, fixed in the world: the tool meets it at
  /// theta - theta0 + turned. The across part acts through cos of that, the along part through -sin,
  /// the turn part (the gripper's own angular deceleration) not at all. 1 at theta0 and turned 0.
  template <typename T>
  T pushFactor(const T& theta, const T& theta0, double turned = 0.0) const {
    using std::cos;
    using std::sin;
    const T delta = theta - theta0 + T(turned);
    return T(1.0 - turn_share) * cos(delta) - T(along_share) * sin(delta) + T(turn_share);
  }
  /// The cruise's inertial torque at tool angle theta, as a fraction of -J theta_dot_0^2: the pivot
  /// point moves at L theta_dot_0 (across r_perp and along r_hat at theta0) in a frame turning at
  /// turn_share theta_dot_0, so it accelerates at turn_share L theta_dot_0^2 (along r_perp by the
  /// along share, against r_hat by the across share) and the tool feels
  /// -J theta_dot_0^2 turn_share (along cos(delta) + across sin(delta)). Always towards smaller
  /// angles at theta0 on Baxter's stage 1: against an upward pivot, with a downward one. It acts
  /// while the fingers open (opening_speed); 0 without a turn share.
  template <typename T>
  T cruiseFactor(const T& theta, const T& theta0, double turned = 0.0) const {
    using std::cos;
    using std::sin;
    const T delta = theta - theta0 + T(turned);
    return T(turn_share) * (T(along_share) * cos(delta) + T(1.0 - turn_share) * sin(delta));
  }
  bool hasCruiseTorque() const { return turn_share != 0.0; }
  /// rad the gripper has turned t s into the stop from theta_dot_0 (its turn, turn_share of
  /// theta_dot_0, decelerating with the rest): turn_share theta_dot_0 (t - t^2 / 2 T).
  double turnedAt(double t, double theta_dot0) const {
    const double total = duration(theta_dot0);
    const double s = std::min(std::max(t, 0.0), total);
    return total > 0.0 ? turn_share * theta_dot0 * (s - s * s / (2.0 * total)) : 0.0;
  }
  /// Throws std::invalid_argument unless the deceleration is > 0 (infinity allowed), the step > 0,
  /// both shares finite and within kMaxStopShare, the opening speed finite and >= 0 and the ramp's
  /// acceleration and grip finite and >= 0.
  void validate() const;
};

/// Throws std::invalid_argument unless the fingers' opening speed (m/s) is finite and >= 0: the
/// check of StopProfile::validate, for settings that hold only the speed.
void validateOpeningSpeed(double opening_speed);

/// |share| a stop profile accepts: Baxter's stage 1 measured 0.22-0.33 turn and 0.1-1.1 along;
/// beyond this the stage-1 motion is not a pivot any more.
constexpr double kMaxStopShare = 5.0;

namespace detail {

/// Where the tool comes to rest relative to the gripper after stage 1's ramp (stop.ramp_acceleration,
/// stop.grip_distance): from rest at theta0, it feels the ramp's inertial torque
/// -(pi/2) J beta_r sin(pi t / T_r) sgn(theta_dot_0) pushFactor (T_r = |theta_dot_0| / beta_r, the
/// cosine ramp's rate) in the closed grip, and the curve of the growing velocity (cruiseFactor times
/// -J (s(t) theta_dot_0)^2, s the ramp's scale: against an upward pivot, with a downward one); where
/// that exceeds the grip's holding torque the tool slips back, and friction stops it again in the
/// cruise, under the full curve. theta0 itself when the grip holds the ramp's peak with the curve
/// (no integration: the common case costs two comparisons).
template <typename T>
T slipDuringRamp(const PivotModel<T>& model, const T& theta0, double theta_dot0, const StopProfile& stop,
                 const IntegrationOptions& options) {
  using std::cos;
  using std::sin;
  // A grip at or beyond d0 holds nothing: no stage 1 to model (the planner never commands one).
  if (!stop.hasRamp() || theta_dot0 == 0.0 || !(model.squeeze(stop.grip_distance) > 0.0)) return theta0;
  const double j = model.tool.pivotInertia();
  constexpr double kHalfPi = 1.5707963267948966;
  const double peak = kHalfPi * j * stop.ramp_acceleration;
  const T curve = T(-j * theta_dot0 * theta_dot0);  // times cruiseFactor, at full speed
  const double holding = detail::value(model.holdingTorque(stop.grip_distance));
  if (!(peak + std::abs(detail::value(curve * stop.cruiseFactor(theta0, theta0))) > holding)) return theta0;
  const double duration = std::abs(theta_dot0) / stop.ramp_acceleration;
  const int steps = std::max(4, static_cast<int>(std::ceil(duration / stop.max_step)));
  const double h = duration / steps;
  const double sign = theta_dot0 < 0.0 ? -1.0 : 1.0;
  PivotState<T> state{theta0, T(0)};
  for (int k = 0; k < steps; ++k) {
    const double phase = 2.0 * kHalfPi * (k + 0.5) / steps, scale = 0.5 * (1.0 - cos(phase));
    const T external = T(-sign * peak * sin(phase)) * stop.pushFactor(state.theta, theta0) +
                       T(scale * scale) * curve * stop.cruiseFactor(state.theta, theta0);
    advance(model, state, h, stop.grip_distance, external, options);
  }
  // The cruise: friction stops the slip under the full curve (bounded: the curve alone never
  // exceeds the closed grip on Baxter's stage 1, but a belief may say otherwise).
  for (int k = 0; k < 250 && detail::value(state.omega) != 0.0; ++k)
    advance(model, state, stop.max_step, stop.grip_distance, curve * stop.cruiseFactor(state.theta, theta0), options);
  return state.theta;
}

}  // namespace detail

/// The tool's whole motion after a stage 1 that would give theta_dot_0 on an instantaneous stop:
/// first stage 1's ramp, which slips it back where the closed grip holds less than the ramp's
/// inertial torque (stop.ramp_acceleration; detail::slipDuringRamp; or from stop.release_angle as
/// measured), then
/// at rest relative to the gripper at theta0 until the opening fingers (stop.opening_speed, arriving
/// at d when the stop begins) hold less than the cruise's inertial torque (cruiseFactor), which then
/// turns it while they open on; during the stop at d, pushed by the
/// stop's inertial torque J beta sgn(theta_dot_0) stop.pushFactor(theta, theta0) while it lasts (the
/// coupling's c times the pivot's deceleration L beta, whatever the coupling), then turning freely
/// until it first stops (`simulate`). Instantaneous: exactly simulate(model, theta0, theta_dot_0,
/// d). stop_time counts from the start of the stop. Throws std::invalid_argument on bad input.
template <typename T>
RotationResult<T> simulateRelease(const PivotModel<T>& model, const NonDeduced<T>& theta0,
                                  const NonDeduced<T>& theta_dot0, double d, const StopProfile& stop,
                                  const IntegrationOptions& options = {}) {
  using std::cos;
  // The paper's model first, unvalidated: the planner's tables take this path ~10^4 times.
  if (stop.deceleration == std::numeric_limits<double>::infinity()) return simulate(model, theta0, theta_dot0, d, options);
  stop.validate();
  if (detail::value(theta_dot0) == 0.0 || model.squeeze(d) <= 0.0) return simulate(model, theta0, theta_dot0, d, options);
  validatePivotInputs(detail::value(theta0), detail::value(theta_dot0), d);
  model.validate();
  const double duration = stop.duration(detail::value(theta_dot0));
  const int steps = std::max(4, static_cast<int>(std::ceil(duration / stop.max_step)));
  const double h = duration / steps;
  // The stop's torque is J d(theta_dot_0 - equivalent velocity)/dt: J beta, with its sign.
  const T push = T(model.tool.pivotInertia() * stop.deceleration * (detail::value(theta_dot0) < 0 ? -1.0 : 1.0));
  const double velocity = detail::value(theta_dot0);
  // theta0 stays the reference of the pivot's motion (the executor's law is set from the angle
  // measured before the attempt); the ramp may have left the tool elsewhere relative to it, as
  // measured or as modelled.
  PivotState<T> state{std::isfinite(stop.release_angle) ? T(stop.release_angle)
                                                        : detail::slipDuringRamp(model, T(theta0), velocity, stop, options),
                      T(0)};
  const T curve = T(-model.tool.pivotInertia() * velocity * velocity);  // times cruiseFactor
  if (stop.hasCruiseTorque() && stop.opening_speed > 0.0) {
    // The last of the opening, while the arm cruises: from the squeeze that just holds the cruise's
    // torque down to d's (linear in time at opening_speed); before it the grip holds the tool.
    const double torque = std::abs(detail::value(curve * stop.cruiseFactor(state.theta, theta0)));
    const double holding = detail::value(model.holdingTorque(d)), squeeze = model.squeeze(d);
    if (torque > holding && squeeze > 0.0) {
      const double from = std::min(squeeze * torque / holding, squeeze + 0.01);  // squeeze where slip begins
      const double duration_open = (from - squeeze) / stop.opening_speed;
      const int n = std::max(2, static_cast<int>(std::ceil(duration_open / stop.max_step)));
      const double dt = duration_open / n;
      for (int k = 0; k < n; ++k) {
        const double s_mid = from - stop.opening_speed * (k + 0.5) * dt;
        advance(model, state, dt, model.tool.d0 - s_mid, curve * stop.cruiseFactor(state.theta, theta0), options);
      }
    }
  }
  // The stop. (The curve of the joints' own braking, J-dot q-dot, is smaller than the cruise's and is
  // left out: docs/model.md, Findings.)
  for (int k = 0; k < steps; ++k) {
    const T external = push * stop.pushFactor(state.theta, theta0, stop.turnedAt((k + 0.5) * h, velocity));
    advance(model, state, h, d, external, options);
  }
  RotationResult<T> result = simulate(model, state.theta, state.omega, d, options);
  result.stop_time = result.stop_time + T(duration);
  return result;
}

}  // namespace baxter_pivoting
