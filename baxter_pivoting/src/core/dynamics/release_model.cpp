// Non-template parts of the stage-2 release model (release_model.h).
#include "baxter_pivoting/dynamics/release_model.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {

InertialCoupling parseInertialCoupling(const std::string& name, const std::string& what) {
  if (name == "rigid_body") return InertialCoupling::kRigidBody;
  if (name == "eq7") return InertialCoupling::kEq7;
  throw std::invalid_argument(what + " must be rigid_body or eq7 (got '" + name.substr(0, 40) + "')");
}

const char* toString(InertialCoupling coupling) {
  return coupling == InertialCoupling::kEq7 ? "eq7" : "rigid_body";
}

double couplingLength(const ToolParameters& tool, InertialCoupling coupling) {
  validation::requirePositive(tool.radius, "tool radius r");
  if (coupling == InertialCoupling::kEq7) return tool.radius;
  validation::requirePositive(tool.mass, "tool mass m");
  validation::requireNonNegative(tool.inertia, "tool inertia I");
  return tool.pivotInertia() / (tool.mass * tool.radius);
}

void StopProfile::validate() const {
  if (!(deceleration > 0.0))
    throw std::invalid_argument("stop deceleration must be > 0 rad/s^2 (infinity: instantaneous; got " +
                                formatNumber(deceleration) + ")");
  validation::requirePositive(max_step, "stop integration step");
  for (const auto& [share, name] : {std::pair{turn_share, "the stop's turn share"}, std::pair{along_share, "the stop's along share"}})
    if (!(std::abs(share) <= kMaxStopShare))
      throw std::invalid_argument(std::string(name) + " must be finite and within +-" + formatNumber(kMaxStopShare) +
                                  " of theta_dot_0 (got " + formatNumber(share) + ")");
  validateOpeningSpeed(opening_speed);
  for (const auto& [value, name] : {std::pair{ramp_acceleration, "stage 1's ramp acceleration (rad/s^2)"},
                                    std::pair{grip_distance, "stage 1's grip distance (m)"}})
    if (!(value >= 0.0) || !std::isfinite(value))
      throw std::invalid_argument(std::string(name) + " must be finite and >= 0 (got " + formatNumber(value) + ")");
  if (std::isinf(release_angle)) throw std::invalid_argument("the measured release angle must be finite or NaN");
}

void validateOpeningSpeed(double opening_speed) {
  if (!(opening_speed >= 0.0) || !std::isfinite(opening_speed))
    throw std::invalid_argument("the fingers' opening speed must be finite and >= 0 m/s (got " +
                                formatNumber(opening_speed) + ")");
}

}  // namespace baxter_pivoting
