// The friction estimator's configuration: the names of its losses and prior centres, and its checks.
#include "baxter_pivoting/estimator/friction_config.h"

#include <cmath>
#include <stdexcept>

#include "baxter_pivoting/dynamics/release_model.h"
#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {

namespace {
void requireFinitePositive(double x, const char* name) { validation::requirePositive(x, name); }
}  // namespace

LossType parseLossType(const std::string& name) {
  if (name == "none") return LossType::kNone;
  if (name == "huber") return LossType::kHuber;
  if (name == "cauchy") return LossType::kCauchy;
  throw std::invalid_argument("loss type must be none, huber or cauchy (got \"" + name + "\")");
}

const char* toString(LossType type) {
  switch (type) {
    case LossType::kNone:
      return "none";
    case LossType::kHuber:
      return "huber";
    case LossType::kCauchy:
      return "cauchy";
  }
  return "?";
}

PriorCentre parsePriorCentre(const std::string& name) {
  if (name == "prior") return PriorCentre::kConfigured;
  if (name == "previous") return PriorCentre::kPreviousEstimate;
  throw std::invalid_argument("prior centre must be prior or previous (got \"" + name + "\")");
}

void FrictionEstimatorConfig::validate() const {
  tool.validate();
  validateOpeningSpeed(opening_speed);
  requireFinitePositive(mu_min, "mu lower bound");
  requireFinitePositive(xi_min, "xi lower bound");
  requireFinitePositive(mu_max, "mu upper bound");
  requireFinitePositive(xi_max, "xi upper bound");
  if (!(mu_min < mu_max)) throw std::invalid_argument("mu bounds must satisfy min < max");
  if (!(xi_min < xi_max)) throw std::invalid_argument("xi bounds must satisfy min < max");
  requireFinitePositive(prior_mu, "prior mu");
  requireFinitePositive(prior_xi, "prior xi");
  if (prior_mu < mu_min || prior_mu > mu_max) throw std::invalid_argument("prior mu must lie inside the mu bounds");
  if (prior_xi < xi_min || prior_xi > xi_max) throw std::invalid_argument("prior xi must lie inside the xi bounds");
  requireFinitePositive(prior_weight, "prior weight");
  requireFinitePositive(loss_scale, "loss scale");
  requireFinitePositive(angle_sigma, "angle sigma");
  if (!(std::isfinite(finger_sigma) && finger_sigma >= 0.0 && finger_sigma < tool.d0))
    throw std::invalid_argument("finger sigma must be >= 0 and below d0 (got " + formatNumber(finger_sigma) + ")");
  if (max_iterations < 1) throw std::invalid_argument("max iterations must be >= 1");
  if (!std::isfinite(min_rotation) || min_rotation < 0.0) throw std::invalid_argument("min rotation must be >= 0");
  if (!std::isfinite(min_release_slip) || min_release_slip < 0.0)
    throw std::invalid_argument("min release slip must be >= 0 (got " + formatNumber(min_release_slip) + ")");
  requireFinitePositive(identifiability_log_sigma, "identifiability log sigma");
  limits.validate();
}

void ObservationLimits::validate() const {
  if (!(max_initial_velocity > 0.0)) throw std::invalid_argument("limits: max initial velocity must be > 0");
  if (!(std::isfinite(min_finger_distance) && min_finger_distance >= 0.0 && min_finger_distance < max_finger_distance))
    throw std::invalid_argument("limits: the gripper's range must satisfy 0 <= min finger distance < max");
  if (!(min_angle < max_angle)) throw std::invalid_argument("limits: the angle range must satisfy min < max");
  if (!(std::isfinite(max_weight) && max_weight > 0.0))
    throw std::invalid_argument("limits: max weight must be finite and > 0");
}

}  // namespace baxter_pivoting
