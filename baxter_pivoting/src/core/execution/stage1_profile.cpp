// Stage 1's pivot-point velocity (Eq. 7 backwards) and its ramp-and-cruise profile.
#include "baxter_pivoting/execution/stage1_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {

namespace {
using validation::requireNonNegative;
void requireFiniteValue(double x, const std::string& name) { validation::requireFinite(x, name); }
void requirePositiveValue(double x, const std::string& name) { validation::requirePositive(x, name); }
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double PivotPointVelocity::linearSpeed() const { return std::hypot(v_x, v_y); }

PivotPointVelocity stage1Velocity(double theta_dot0, double theta, double radius, double rotation_fraction) {
  requireFiniteValue(theta_dot0, "initial angular velocity");
  requireFiniteValue(theta, "tool angle");
  requirePositiveValue(radius, "tool radius");
  requireFiniteValue(rotation_fraction, "rotation fraction");
  if (rotation_fraction < 0.0 || rotation_fraction > 1.0)
    throw std::invalid_argument("rotation fraction must be in [0, 1] (got " + formatNumber(rotation_fraction) + ")");
  PivotPointVelocity v;
  v.omega_z = rotation_fraction * theta_dot0;
  // Eq. 7 backwards, in the one place it is written (the dynamics core).
  gripperVelocityForAngularVelocity(theta_dot0, v.omega_z, theta, radius, &v.v_x, &v.v_y);
  return v;
}

double Stage1Profile::scaleAt(double t) const {
  if (t <= 0.0) return 0.0;
  if (t >= ramp_time) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * t / ramp_time));
}

double Stage1Profile::travelAt(double t) const {
  if (t <= 0.0) return 0.0;
  if (t >= ramp_time) return 0.5 * ramp_time + (t - ramp_time);
  return 0.5 * t - ramp_time / (2.0 * kPi) * std::sin(kPi * t / ramp_time);
}

double Stage1Profile::peakScaleRate() const { return ramp_time > 0.0 ? 0.5 * kPi / ramp_time : 0.0; }

double Stage1Profile::timeAtScale(double scale) const {
  return ramp_time / kPi * std::acos(1.0 - 2.0 * std::min(1.0, std::max(0.0, scale)));
}

Stage1Profile makeStage1Profile(const PivotPointVelocity& velocity, double max_linear_acceleration,
                                double max_angular_acceleration, double cruise_time) {
  requirePositiveValue(max_linear_acceleration, "stage-1 linear acceleration");
  requirePositiveValue(max_angular_acceleration, "stage-1 angular acceleration");
  requireNonNegative(cruise_time, "stage-1 cruise time");
  requireFiniteValue(velocity.v_x, "pivot velocity x");
  requireFiniteValue(velocity.v_y, "pivot velocity y");
  requireFiniteValue(velocity.omega_z, "gripper angular velocity");
  // The cosine ramp's peak acceleration is (pi/2) * speed / ramp_time.
  const double linear = 0.5 * kPi * velocity.linearSpeed() / max_linear_acceleration;
  const double angular = 0.5 * kPi * std::abs(velocity.omega_z) / max_angular_acceleration;
  Stage1Profile profile;
  profile.ramp_time = std::max(linear, angular);
  profile.cruise_time = cruise_time;
  return profile;
}

}  // namespace baxter_pivoting
