// The friction fit's residuals and its objective (see friction_residuals.h and friction_fit.h).
#include "friction_residuals.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "baxter_pivoting/estimator/friction_fit.h"

namespace baxter_pivoting {
namespace friction_residuals {

StopProfile releaseOf(const FrictionObservation& obs, const FrictionEstimatorConfig& c) {
  StopProfile stop = obs.stop(c.opening_speed);
  const bool measured = std::isfinite(obs.release_angle);
  if (measured && std::abs(obs.release_angle - obs.start_angle) > c.min_release_slip) stop.release_angle = obs.release_angle;
  return measured || !c.ramp_slip ? stop.withRamp(0.0, 0.0) : stop;
}

/// The same for double, with the configuration's tool, release and integrator.
double predictedAngle(const FrictionObservation& obs, const FrictionEstimatorConfig& c, double mu, double xi, double d) {
  return predictedAngle(obs, obs.tool(c.tool), releaseOf(obs, c), c.integration, mu, xi, d);
}

namespace {

ceres::LossFunction* makeLoss(LossType type, double scale_rad, double sigma) {
  // The residuals are in units of sigma, so the loss scale is too.
  const double a = scale_rad / sigma;
  switch (type) {
    case LossType::kHuber:
      return new ceres::HuberLoss(a);
    case LossType::kCauchy:
      return new ceres::CauchyLoss(a);
    case LossType::kNone:
      break;
  }
  return nullptr;
}

}  // namespace

double residualScale(const FrictionObservation& obs, const FrictionEstimatorConfig& c, double factor) {
  return std::sqrt(obs.weight > 0.0 ? obs.weight : 1.0) / c.angle_sigma * factor;
}

/// fingerNoiseFactor of every observation at p = (ln mu, ln xi).
std::vector<double> noiseFactors(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c,
                                 const double* p) {
  std::vector<double> factors;
  factors.reserve(observations.size());
  for (const auto& obs : observations) factors.push_back(fingerNoiseFactor(obs, c, std::exp(p[0]), std::exp(p[1])));
  return factors;
}

std::unique_ptr<ceres::Problem> buildProblem(const std::vector<FrictionObservation>& observations,
                                             const FrictionEstimatorConfig& c, const std::vector<double>& factors,
                                             double centre_mu, double centre_xi, LossType loss, double loss_scale,
                                             double* p) {
  auto problem = std::make_unique<ceres::Problem>();
  // Shared, owned once. Its scale is in angle_sigma's units: an observation the finger error makes
  // noisier (factor < 1) must stray further before it counts as an outlier.
  ceres::LossFunction* loss_function = makeLoss(loss, loss_scale, c.angle_sigma);
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const FrictionObservation& obs = observations[i];
    problem->AddResidualBlock(new ceres::AutoDiffCostFunction<AngleResidual, 1, 2>(new AngleResidual(
                                  obs, obs.tool(c.tool), c.integration, residualScale(obs, c, factors[i]), releaseOf(obs, c))),
                              loss_function, p);
  }
  // The prior residuals are in units of its sd: the tails begin one sd from the centre.
  problem->AddResidualBlock(new ceres::AutoDiffCostFunction<PriorResidual, 2, 2>(
                                new PriorResidual(std::log(centre_mu), std::log(centre_xi), c.prior_weight)),
                            makeLoss(c.prior_loss, 1.0, 1.0), p);
  return problem;
}

/// RMS of (predicted - observed) at (mu, xi); infinite when a prediction cannot be made.
double rmsResidual(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c, double mu,
                   double xi) {
  if (observations.empty()) return 0.0;
  double sum_sq = 0.0;
  for (const auto& obs : observations) {
    try {
      const double e = predictedAngle(obs, c, mu, xi, obs.finger_distance) - obs.observed_angle;
      sum_sq += e * e;
    } catch (const std::invalid_argument&) {
      return std::numeric_limits<double>::infinity();
    }
  }
  return std::sqrt(sum_sq / observations.size());
}

}  // namespace friction_residuals

using namespace friction_residuals;

double fingerNoiseFactor(const FrictionObservation& obs, const FrictionEstimatorConfig& c, double mu, double xi) {
  if (!(c.finger_sigma > 0.0)) return 1.0;
  // Central difference over a step well inside the smallest squeeze the gripper makes (0.2 mm),
  // one-sided against first contact: the fingers must still touch the tool at d + h.
  const double d = obs.finger_distance;
  const double h = std::min(1e-5, 0.5 * (obs.tool(c.tool).d0 - d));
  if (!(h > 0.0)) return 1.0;
  try {
    const double up = predictedAngle(obs, c, mu, xi, d + h), down = predictedAngle(obs, c, mu, xi, d - h);
    const double slope = (up - down) / (2.0 * h);  // rad per m
    const double extra = slope * c.finger_sigma;
    if (!std::isfinite(extra)) return 1.0;
    return c.angle_sigma / std::sqrt(c.angle_sigma * c.angle_sigma + extra * extra);
  } catch (const std::invalid_argument&) {
    return 1.0;
  }
}

double fitObjective(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c,
                    double centre_mu, double centre_xi, double mu, double xi) {
  double p[2] = {std::log(mu), std::log(xi)};
  const std::vector<double> factors = noiseFactors(observations, c, p);
  auto problem = buildProblem(observations, c, factors, centre_mu, centre_xi, c.loss, c.loss_scale, p);
  double cost = 0.0;
  if (!problem->Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr) || !std::isfinite(cost))
    return std::numeric_limits<double>::infinity();
  // Each residual's sd is angle_sigma / factor: its normaliser, so that a point where the finger
  // error makes the angles noisier does not explain them better merely by expecting more noise.
  for (double f : factors) cost -= std::log(f);
  return cost;
}

}  // namespace baxter_pivoting
