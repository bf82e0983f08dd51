// The checks of a friction observation (see friction_observation.h).
#include "baxter_pivoting/estimator/friction_observation.h"

#include <cmath>
#include <sstream>

namespace baxter_pivoting {

double maxZeroFrictionRotation(const FrictionObservation& o, const FrictionEstimatorConfig& c) {
  // Without friction only gravity changes the speed: energy conservation bounds it by a fall of
  // the centre of mass through 2 r, and the model follows the tool for integration.max_time.
  const ToolParameters t = o.tool(c.tool);
  const double speed =
      std::sqrt(o.initial_velocity * o.initial_velocity + 4.0 * t.mass * t.radius * std::abs(o.gravity.g_p) / t.pivotInertia());
  return speed * c.integration.max_time;
}

std::string invalidObservationReason(const FrictionObservation& o, const FrictionEstimatorConfig& c) {
  std::string reason = invalidObservationReason(o, o.tool(c.tool));
  if (!reason.empty()) return reason;
  const ObservationLimits& l = c.limits;
  std::ostringstream os;
  if (std::abs(o.initial_velocity) > l.max_initial_velocity) {
    os << "initial velocity " << o.initial_velocity << " rad/s exceeds the configured limit " << l.max_initial_velocity
       << " rad/s";
  } else if (o.finger_distance < l.min_finger_distance || o.finger_distance > l.max_finger_distance) {
    os << "finger distance " << o.finger_distance << " m is outside the gripper's range [" << l.min_finger_distance
       << ", " << l.max_finger_distance << "] m";
  } else if (o.start_angle < l.min_angle || o.start_angle > l.max_angle) {
    os << "start angle " << o.start_angle << " rad is outside the measurable range [" << l.min_angle << ", "
       << l.max_angle << "] rad";
  } else if (!std::isnan(o.observed_angle) && (o.observed_angle < l.min_angle || o.observed_angle > l.max_angle)) {
    os << "observed angle " << o.observed_angle << " rad is outside the measurable range [" << l.min_angle << ", "
       << l.max_angle << "] rad";
  } else if (!std::isnan(o.release_angle) && (o.release_angle < l.min_angle || o.release_angle > l.max_angle)) {
    os << "release angle " << o.release_angle << " rad is outside the measurable range [" << l.min_angle << ", "
       << l.max_angle << "] rad";
  } else if (!std::isnan(o.observed_angle) &&
             std::abs(o.observed_angle - o.start_angle) > maxZeroFrictionRotation(o, c)) {
    os << "observed angle " << o.observed_angle << " rad is " << std::abs(o.observed_angle - o.start_angle)
       << " rad from the start, more than the " << maxZeroFrictionRotation(o, c) << " rad the tool can turn at "
       << o.initial_velocity << " rad/s with zero friction in " << c.integration.max_time << " s";
  } else if (!(o.weight > 0.0 && o.weight <= l.max_weight)) {
    os << "weight must lie in (0, " << l.max_weight << "] (got " << o.weight << ")";
  }
  return os.str();
}

namespace {

bool graspFinite(const FrictionObservation& o) {
  return std::isfinite(o.grasp_radius) && o.grasp_radius >= 0.0 && std::isfinite(o.grasp_d0) && o.grasp_d0 >= 0.0;
}

// The checks of the numbers themselves (finite, signs, the stop's and the ramp's ranges), before
// those against the tool and the world; the first that fails is named.
std::string numericProblem(const FrictionObservation& o) {
  std::ostringstream os;
  auto finite = [&](double x, const char* name) {
    if (std::isfinite(x)) return true;
    os << name << " must be finite (got " << x << ")";
    return false;
  };
  if (!finite(o.start_angle, "start angle") || !finite(o.initial_velocity, "initial velocity") ||
      !finite(o.finger_distance, "finger distance") || !finite(o.gravity.g_p, "gravity") ||
      !finite(o.gravity.direction, "gravity direction") || !finite(o.weight, "weight"))
    return os.str();
  if (!(o.stop_deceleration > 0.0)) {
    os << "stop deceleration must be > 0 rad/s^2 (inf: an instantaneous stop; got " << o.stop_deceleration << ")";
    return os.str();
  }
  if (!(std::abs(o.stop_turn_share) <= kMaxStopShare) || !(std::abs(o.stop_along_share) <= kMaxStopShare)) {
    os << "stop shares must be finite and within +-" << kMaxStopShare << " of theta_dot_0 (got turn "
       << o.stop_turn_share << ", along " << o.stop_along_share << ")";
    return os.str();
  }
  if (!(o.ramp_acceleration >= 0.0) || !std::isfinite(o.ramp_acceleration) || !(o.grip_distance >= 0.0) ||
      !std::isfinite(o.grip_distance)) {
    os << "stage 1's ramp acceleration and grip distance must be finite and >= 0 (got " << o.ramp_acceleration << ", "
       << o.grip_distance << ")";
    return os.str();
  }
  if (!graspFinite(o)) {
    os << "the grasp's r and d0 must be finite and >= 0 (0: the configured tool's; got " << o.grasp_radius << ", "
       << o.grasp_d0 << ")";
    return os.str();
  }
  // Infinite observed angles are invalid; NaN means "not measured" and is a rejection instead.
  if (std::isinf(o.observed_angle)) return "observed angle must not be infinite";
  if (std::isinf(o.release_angle)) return "release angle must not be infinite (NaN: not measured)";
  return "";
}

}  // namespace

std::string invalidObservationReason(const FrictionObservation& o, const ToolParameters& tool) {
  const std::string numeric = numericProblem(o);
  if (!numeric.empty()) return numeric;
  std::ostringstream os;
  // Its sign is the pivot's direction (the model is mirror-symmetric; a downward pivot is as
  // informative about mu and xi as an upward one); zero moves nothing.
  if (o.initial_velocity == 0.0) {
    os << "initial velocity must not be 0 rad/s (its sign is the direction; got " << o.initial_velocity << ")";
    return os.str();
  }
  if (!(o.finger_distance > 0.0 && o.finger_distance < tool.d0)) {
    os << "finger distance must lie in (0, d0 = " << tool.d0 << ") m (got " << o.finger_distance << ")";
    return os.str();
  }
  if (std::abs(o.gravity.g_p) > 9.81 + 1e-6) {
    os << "in-plane gravity must satisfy |g_p| <= 9.81 m/s^2 (got " << o.gravity.g_p << ")";
    return os.str();
  }
  if (o.weight < 0.0) {
    os << "weight must be >= 0 (0 means 1; got " << o.weight << ")";
    return os.str();
  }
  return "";
}

std::string rejectionReason(const FrictionObservation& o, double min_rotation) {
  std::ostringstream os;
  if (std::isnan(o.observed_angle)) return "the observed angle is NaN (not measured)";
  const double turned = o.observed_angle - o.start_angle;
  if (std::abs(turned) < min_rotation) {
    os << "the tool did not move (turned " << turned << " rad, less than " << min_rotation << ")";
    return os.str();
  }
  if (turned * o.initial_velocity < 0.0) {
    os << "the tool moved backwards (turned " << turned << " rad for an initial velocity of " << o.initial_velocity
       << " rad/s)";
    return os.str();
  }
  return "";
}

}  // namespace baxter_pivoting
