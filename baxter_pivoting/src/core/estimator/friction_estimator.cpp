// The friction fit (paper Eq. 10) with Ceres: residuals, prior, bounds, robust loss, covariance,
// identifiability, and the stateful estimator used by the node.
#include "baxter_pivoting/estimator/friction_estimator.h"

#include "baxter_pivoting/util/validation.h"
#include "baxter_pivoting/util/format.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace baxter_pivoting {

namespace {

/// The predicted final angle of `obs` at (mu, xi) had the fingers been at `d`, with T = double or
/// ceres::Jet; throws std::invalid_argument outside the model's domain.
template <typename T>
T predictedAngle(const FrictionObservation& obs, const ToolParameters& tool, const StopProfile& stop,
                 const IntegrationOptions& options, const T& mu, const T& xi, double d) {
  PivotModel<T> model;
  model.tool = tool;
  model.friction = FrictionParameters<T>::make(mu, xi);
  model.gravity = obs.gravity;
  return simulateRelease(model, T(obs.start_angle), T(obs.initial_velocity), d, stop, options).final_angle;
}

/// The release an observation is predicted with: its stop, the configuration's opening speed, and
/// stage 1's slip as measured, or as modelled from its ramp (FrictionEstimatorConfig::ramp_slip).
StopProfile releaseOf(const FrictionObservation& obs, const FrictionEstimatorConfig& c) {
  StopProfile stop = obs.stop(c.opening_speed);
  const bool measured = std::isfinite(obs.release_angle);
  if (measured && std::abs(obs.release_angle - obs.start_angle) > c.min_release_slip) stop.release_angle = obs.release_angle;
  return measured || !c.ramp_slip ? stop.withRamp(0.0, 0.0) : stop;
}

/// The same for double, with the configuration's tool, release and integrator.
double predictedAngle(const FrictionObservation& obs, const FrictionEstimatorConfig& c, double mu, double xi, double d) {
  return predictedAngle(obs, c.tool, releaseOf(obs, c), c.integration, mu, xi, d);
}

/// (predicted - observed) * sqrt(weight) / sigma for one observation, the prediction from the
/// dynamics core with T = ceres::Jet: exact derivatives through the closed form (horizontal plane)
/// or through the RK4 integrator and its stop event (gravity). Parameters: p = (ln mu, ln xi).
struct AngleResidual {
  AngleResidual(const FrictionObservation& obs, const ToolParameters& tool, const IntegrationOptions& options,
                double scale, const StopProfile& stop)
      : obs(obs), tool(tool), options(options), scale(scale), stop(stop) {}

  template <typename T>
  bool operator()(const T* p, T* residual) const {
    using std::exp;
    try {
      // kTimeout (still swinging under gravity at the time limit) keeps its last angle: finite,
      // and far from any held observation, so the solver steers away from it.
      const T angle = predictedAngle(obs, tool, stop, options, exp(p[0]), exp(p[1]), obs.finger_distance);
      residual[0] = T(scale) * (angle - T(obs.observed_angle));
    } catch (const std::invalid_argument&) {
      return false;  // outside the model's domain: Ceres rejects the step
    }
    return true;
  }

  FrictionObservation obs;
  ToolParameters tool;
  IntegrationOptions options;
  double scale;
  StopProfile stop;
};

/// prior_weight * (p - ln centre): a weak prior on ln mu and ln xi (Gaussian, or heavy-tailed
/// through FrictionEstimatorConfig::prior_loss).
struct PriorResidual {
  PriorResidual(double log_mu, double log_xi, double weight) : log_mu(log_mu), log_xi(log_xi), weight(weight) {}
  template <typename T>
  bool operator()(const T* p, T* residual) const {
    residual[0] = T(weight) * (p[0] - T(log_mu));
    residual[1] = T(weight) * (p[1] - T(log_xi));
    return true;
  }
  double log_mu, log_xi, weight;
};

/// The prior along one direction of (ln mu, ln xi) only: weight * (w . (p - prior)).
struct DirectionPriorResidual {
  DirectionPriorResidual(const std::array<double, 2>& w, double log_mu, double log_xi, double weight)
      : w0(w[0]), w1(w[1]), log_mu(log_mu), log_xi(log_xi), weight(weight) {}
  template <typename T>
  bool operator()(const T* p, T* residual) const {
    residual[0] = T(weight) * (T(w0) * (p[0] - T(log_mu)) + T(w1) * (p[1] - T(log_xi)));
    return true;
  }
  double w0, w1, log_mu, log_xi, weight;
};

/// How firmly the prior holds a direction the data leave unconstrained: as a measurement of that
/// coordinate with standard deviation 0.1 in ln units, against the data's > identifiability_log_sigma.
constexpr double kWeakDirectionWeight = 10.0;
/// Starts (ln units along the weak direction, from the first fit) of the fits that look for another
/// basin when the first leaves a direction free, and the objective a fit must gain to win.
constexpr double kPlateauStarts[] = {-4.0, -2.0, 2.0, 4.0};
constexpr double kPlateauMinGain = 1e-3;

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

/// `factor`: fingerNoiseFactor's, at the point the residuals are weighted for.
double residualScale(const FrictionObservation& obs, const FrictionEstimatorConfig& c, double factor) {
  return std::sqrt(obs.weight > 0.0 ? obs.weight : 1.0) / c.angle_sigma * factor;
}

/// Re-weightings of the finger error at most per fit, and the change of every factor that ends them.
constexpr int kMaxWeightingPasses = 10;
constexpr double kWeightTolerance = 1e-9;

double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

/// fingerNoiseFactor of every observation at p = (ln mu, ln xi).
std::vector<double> noiseFactors(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c,
                                 const double* p) {
  std::vector<double> factors;
  factors.reserve(observations.size());
  for (const auto& obs : observations) factors.push_back(fingerNoiseFactor(obs, c, std::exp(p[0]), std::exp(p[1])));
  return factors;
}

void requireFinitePositive(double x, const char* name) { validation::requirePositive(x, name); }

std::string describeDirection(const std::array<double, 2>& v) {
  std::ostringstream os;
  os.precision(2);
  if (std::abs(v[0]) >= 0.9) {
    os << "mu (xi is determined)";
  } else if (std::abs(v[1]) >= 0.9) {
    os << "xi (mu is determined)";
  } else {
    os << "the combination (d ln mu, d ln xi) = (" << v[0] << ", " << v[1]
       << "): the data fix only a trade-off between mu and xi";
  }
  return os.str();
}

/// Data-only information about (ln mu, ln xi): J^T J of the scaled angle residuals at p, and its
/// weakest direction. Without observations both directions are unconstrained.
void assessIdentifiability(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c,
                           const std::vector<double>& factors, const double* p, FrictionFit* fit) {
  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const FrictionObservation& obs = observations[i];
    ceres::AutoDiffCostFunction<AngleResidual, 1, 2> cost(
        new AngleResidual(obs, c.tool, c.integration, residualScale(obs, c, factors[i]), releaseOf(obs, c)));
    double r = 0.0, jac[2] = {0.0, 0.0};
    const double* params[] = {p};
    double* jacobians[] = {jac};
    if (!cost.Evaluate(params, &r, jacobians)) continue;
    const Eigen::Vector2d g(jac[0], jac[1]);
    info += g * g.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(info);
  const double lambda_min = std::max(eig.eigenvalues()(0), 0.0);
  Eigen::Vector2d v = eig.eigenvectors().col(0);
  if (v(0) < 0 || (v(0) == 0 && v(1) < 0)) v = -v;
  fit->weak_direction = {v(0), v(1)};
  fit->weak_direction_log_sigma =
      lambda_min > 0.0 ? 1.0 / std::sqrt(lambda_min) : std::numeric_limits<double>::infinity();
  fit->rank_deficient = !(fit->weak_direction_log_sigma <= c.identifiability_log_sigma);
}

/// Covariance of (mu, xi) from Ceres (in ln space, prior included), mapped by diag(mu, xi).
void computeCovariance(ceres::Problem& problem, double* p, FrictionFit* fit) {
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(options);
  std::vector<std::pair<const double*, const double*>> blocks = {{p, p}};
  double c_log[4];
  fit->covariance_valid = covariance.Compute(blocks, &problem) && covariance.GetCovarianceBlock(p, p, c_log);
  if (!fit->covariance_valid) return;
  const double s[2] = {fit->mu, fit->xi};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) fit->covariance[2 * i + j] = s[i] * s[j] * c_log[2 * i + j];
  for (double x : fit->covariance) fit->covariance_valid = fit->covariance_valid && std::isfinite(x);
}

struct SolveOutcome {
  bool usable = false, converged = false;
  int iterations = 0;
};

/// Builds the problem (angle residuals with `loss`, prior residuals) over p and solves it in place.
SolveOutcome solve(ceres::Problem& problem, const FrictionEstimatorConfig& c, double* p) {
  problem.SetParameterLowerBound(p, 0, std::log(c.mu_min));
  problem.SetParameterUpperBound(p, 0, std::log(c.mu_max));
  problem.SetParameterLowerBound(p, 1, std::log(c.xi_min));
  problem.SetParameterUpperBound(p, 1, std::log(c.xi_max));
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = c.max_iterations;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.num_threads = 1;
  // Tight: the finger error's re-weighting (fitFriction) moves the cost by less than 1e-10 of it, and
  // a looser stop would end each pass where it began, leaving the fit dependent on its start.
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  SolveOutcome out;
  // A non-finite cost (an absurd observation) can still end in "convergence": the cost cannot
  // change. Such a solution is never usable.
  out.usable = summary.IsSolutionUsable() && std::isfinite(summary.final_cost) && std::isfinite(p[0]) &&
               std::isfinite(p[1]);
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  return out;
}

/// `factors`: each observation's fingerNoiseFactor (held fixed during the solve).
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
                                  obs, c.tool, c.integration, residualScale(obs, c, factors[i]), releaseOf(obs, c))),
                              loss_function, p);
  }
  // The prior residuals are in units of its sd: the tails begin one sd from the centre.
  problem->AddResidualBlock(new ceres::AutoDiffCostFunction<PriorResidual, 2, 2>(
                                new PriorResidual(std::log(centre_mu), std::log(centre_xi), c.prior_weight)),
                            makeLoss(c.prior_loss, 1.0, 1.0), p);
  return problem;
}

double clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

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

double maxZeroFrictionRotation(const FrictionObservation& o, const FrictionEstimatorConfig& c) {
  // Without friction only gravity changes the speed: energy conservation bounds it by a fall of
  // the centre of mass through 2 r, and the model follows the tool for integration.max_time.
  const ToolParameters& t = c.tool;
  const double speed =
      std::sqrt(o.initial_velocity * o.initial_velocity + 4.0 * t.mass * t.radius * std::abs(o.gravity.g_p) / t.pivotInertia());
  return speed * c.integration.max_time;
}

std::string invalidObservationReason(const FrictionObservation& o, const FrictionEstimatorConfig& c) {
  std::string reason = invalidObservationReason(o, c.tool);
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

std::string invalidObservationReason(const FrictionObservation& o, const ToolParameters& tool) {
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
  // Infinite observed angles are invalid; NaN means "not measured" and is a rejection instead.
  if (std::isinf(o.observed_angle)) return "observed angle must not be infinite";
  if (std::isinf(o.release_angle)) return "release angle must not be infinite (NaN: not measured)";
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

double fingerNoiseFactor(const FrictionObservation& obs, const FrictionEstimatorConfig& c, double mu, double xi) {
  if (!(c.finger_sigma > 0.0)) return 1.0;
  // Central difference over a step well inside the smallest squeeze the gripper makes (0.2 mm),
  // one-sided against first contact: the fingers must still touch the tool at d + h.
  const double d = obs.finger_distance;
  const double h = std::min(1e-5, 0.5 * (c.tool.d0 - d));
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

namespace {
/// fitFriction from one start.
FrictionFit fitFrictionFrom(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c,
                            double centre_mu, double centre_xi, double start_mu, double start_xi) {
  FrictionFit fit;
  fit.observations_used = observations.size();
  std::vector<double> factors(observations.size(), 1.0);
  double p[2] = {std::log(clamp(start_mu, c.mu_min, c.mu_max)), std::log(clamp(start_xi, c.xi_min, c.xi_max))};
  const double start[2] = {p[0], p[1]};
  if (observations.empty()) {
    p[0] = std::log(centre_mu);
    p[1] = std::log(centre_xi);
    fit.converged = true;
  } else {
    // Graduated robustness: far from the solution every residual looks like an outlier to a
    // Cauchy loss of a few centiradians, which flattens the cost and stalls the solver. A first
    // solve with a 10x wider scale finds the basin; the configured loss then down-weights the
    // observations that still disagree.
    SolveOutcome outcome;
    if (c.loss != LossType::kNone) {
      auto wide = buildProblem(observations, c, noiseFactors(observations, c, p), centre_mu, centre_xi, c.loss,
                               10.0 * c.loss_scale, p);
      outcome = solve(*wide, c, p);
      fit.iterations += outcome.iterations;
      if (!outcome.usable) {
        p[0] = start[0];
        p[1] = start[1];
      }
    }
    // The finger error's share of each residual's sd depends on the estimate: weighted where the
    // last solve ended, then again from each solution until the weights stand still, so that the
    // fit is the same whichever start it came from (a restart's restore and the live updates).
    std::unique_ptr<ceres::Problem> problem;
    const int passes = c.finger_sigma > 0.0 ? kMaxWeightingPasses : 1;
    for (int pass = 0; pass < passes; ++pass) {
      const double before[2] = {p[0], p[1]};
      const SolveOutcome previous = outcome;
      const std::vector<double> next = noiseFactors(observations, c, p);
      if (pass > 0 && maxDifference(next, factors) < kWeightTolerance) break;
      factors = next;
      problem = buildProblem(observations, c, factors, centre_mu, centre_xi, c.loss, c.loss_scale, p);
      outcome = solve(*problem, c, p);
      fit.iterations += outcome.iterations;
      if (!outcome.usable) {
        p[0] = pass == 0 ? start[0] : before[0];
        p[1] = pass == 0 ? start[1] : before[1];
        if (pass > 0) outcome = previous;  // the previous pass's solution stands
        break;
      }
    }
    fit.converged = outcome.usable && outcome.converged;
    fit.failed = !outcome.usable;
    fit.mu = std::exp(p[0]);
    fit.xi = std::exp(p[1]);
    if (!fit.failed) computeCovariance(*problem, p, &fit);
  }
  fit.mu = std::exp(p[0]);
  fit.xi = std::exp(p[1]);
  if (observations.empty()) {
    // Prior only: ln mu and ln xi independent with standard deviation 1/prior_weight.
    const double v = 1.0 / (c.prior_weight * c.prior_weight);
    fit.covariance = {fit.mu * fit.mu * v, 0.0, 0.0, fit.xi * fit.xi * v};
    fit.covariance_valid = true;
  }

  fit.rms = rmsResidual(observations, c, fit.mu, fit.xi);
  if (!std::isfinite(fit.rms) && !fit.failed) {
    // A solution whose residuals are not finite is no solution: back to the start.
    fit.failed = true;
    p[0] = start[0];
    p[1] = start[1];
    fit.mu = std::exp(p[0]);
    fit.xi = std::exp(p[1]);
    fit.rms = rmsResidual(observations, c, fit.mu, fit.xi);
  }
  if (fit.failed) {
    fit.converged = false;
    fit.covariance_valid = false;
  }
  if (!fit.failed && c.finger_sigma > 0.0) factors = noiseFactors(observations, c, p);
  assessIdentifiability(observations, c, factors, p, &fit);
  if (fit.rank_deficient && !fit.failed && !observations.empty()) {
    // Along the direction the data leave unconstrained the fit wanders with their noise (data-only
    // sd above identifiability_log_sigma: two pivots at one finger distance moved it by a factor
    // of 8 in mu and 3.5 in xi, and the next plan missed by 0.28 rad). The prior decides it: the
    // same fit with the prior's coordinate along that direction held. The data-determined
    // combination stays the data's; the verdict, the direction and the covariance stay those of
    // the free fit (the uncertainty along it is the data's, not the prior's).
    double held[2] = {p[0], p[1]};
    auto problem = buildProblem(observations, c, factors, centre_mu, centre_xi, c.loss, c.loss_scale, held);
    problem->AddResidualBlock(new ceres::AutoDiffCostFunction<DirectionPriorResidual, 1, 2>(new DirectionPriorResidual(
                                  fit.weak_direction, std::log(centre_mu), std::log(centre_xi), kWeakDirectionWeight)),
                              nullptr, held);
    const SolveOutcome outcome = solve(*problem, c, held);
    fit.iterations += outcome.iterations;
    const double rms = outcome.usable ? rmsResidual(observations, c, std::exp(held[0]), std::exp(held[1]))
                                      : std::numeric_limits<double>::infinity();
    if (outcome.usable && std::isfinite(rms)) {
      // The free fit's covariance in ln units, carried to the held point: scaled by diag(mu, xi).
      const double rm = std::exp(held[0] - p[0]), rx = std::exp(held[1] - p[1]);
      fit.covariance = {fit.covariance[0] * rm * rm, fit.covariance[1] * rm * rx, fit.covariance[2] * rm * rx,
                        fit.covariance[3] * rx * rx};
      p[0] = held[0];
      p[1] = held[1];
      fit.mu = std::exp(p[0]);
      fit.xi = std::exp(p[1]);
      fit.rms = rms;
      fit.converged = fit.converged && outcome.converged;
    }
  }

  std::ostringstream os;
  os.precision(4);
  if (observations.empty()) {
    os << "no observations: the prior";
  } else if (fit.failed) {
    os << "fit of " << observations.size() << " observation(s) failed (non-finite cost or residuals): mu " << fit.mu
       << ", xi " << fit.xi << " kept";
  } else {
    os << "fit of " << observations.size() << " observation(s): mu " << fit.mu << ", xi " << fit.xi << ", rms "
       << fit.rms << " rad" << (fit.converged ? "" : " (not converged)");
  }
  if (fit.rank_deficient && !fit.failed) {
    os << "; the observations leave " << describeDirection(fit.weak_direction) << " unconstrained (data-only sd "
       << fit.weak_direction_log_sigma << " in ln units), the prior decides it";
  }
  fit.message = os.str();
  return fit;
}
}  // namespace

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

FrictionFit fitFriction(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c,
                        double centre_mu, double centre_xi, double start_mu, double start_xi) {
  FrictionFit fit = fitFrictionFrom(observations, c, centre_mu, centre_xi, start_mu, start_xi);
  if (!fit.rank_deficient || fit.failed || observations.size() < 2) return fit;
  // A direction the data seem to leave free may be a plateau, not the data's verdict: with xi far
  // too low the Coulomb term moves no angle, so ln xi has no gradient there and the fit stays where
  // the paper's guess (xi 1) put it, whatever the pivots at other grips say (mu 2x, xi 1.5x the
  // paper's: 3 pivots at 3 grips ended at xi -95 %, rms 0.022 rad against the world's 0.005).
  // Fits from starts along that direction find another basin if there is one; the likelier wins.
  double best = fitObjective(observations, c, centre_mu, centre_xi, fit.mu, fit.xi);
  const std::array<double, 2> w = fit.weak_direction;
  for (double k : kPlateauStarts) {
    const double mu = fit.mu * std::exp(k * w[0]), xi = fit.xi * std::exp(k * w[1]);
    FrictionFit other = fitFrictionFrom(observations, c, centre_mu, centre_xi, mu, xi);
    if (other.failed) continue;
    const double objective = fitObjective(observations, c, centre_mu, centre_xi, other.mu, other.xi);
    if (objective < best - kPlateauMinGain) {
      best = objective;
      other.iterations += fit.iterations;
      fit = std::move(other);
    }
  }
  return fit;
}

FrictionEstimator::FrictionEstimator(const FrictionEstimatorConfig& config)
    : config_(config), prior_mu_(config.prior_mu), prior_xi_(config.prior_xi) {
  config_.validate();
  refit();
}

std::string FrictionEstimator::problemWith(const FrictionObservation& obs) const {
  const std::string reason = invalidObservationReason(obs, config_);
  return reason.empty() ? rejectionReason(obs, config_.min_rotation) : reason;
}

FrictionEstimator::AddResult FrictionEstimator::add(const FrictionObservation& obs) {
  const auto results = addBatch({obs});
  return results.front();
}

std::vector<FrictionEstimator::AddResult> FrictionEstimator::addBatch(
    const std::vector<FrictionObservation>& observations) {
  std::vector<AddResult> results;
  results.reserve(observations.size());
  const std::size_t before = observations_.size();
  for (const auto& obs : observations) {
    std::string reason = invalidObservationReason(obs, config_);
    if (!reason.empty()) {
      results.push_back({Verdict::kInvalid, reason});
      continue;
    }
    reason = rejectionReason(obs, config_.min_rotation);
    if (!reason.empty()) {
      ++rejected_;
      results.push_back({Verdict::kRejected, reason});
      continue;
    }
    observations_.push_back(obs);
    results.push_back({Verdict::kAccepted, ""});
  }
  if (observations_.size() > before && !refit()) {
    // The fit with them failed: they go, the previous estimate stays.
    observations_.resize(before);
    for (auto& r : results) {
      if (r.verdict != Verdict::kAccepted) continue;
      r = {Verdict::kRejected, "the fit with it failed (non-finite cost); previous estimate kept"};
      ++rejected_;
    }
  }
  return results;
}

void FrictionEstimator::reset() { reset(config_.prior_mu, config_.prior_xi); }

void FrictionEstimator::reset(double mu, double xi) {
  if (!std::isfinite(mu) || !std::isfinite(xi) || mu < config_.mu_min || mu > config_.mu_max || xi < config_.xi_min ||
      xi > config_.xi_max) {
    std::ostringstream os;
    os << "the prior (mu " << mu << ", xi " << xi << ") must be finite and inside the bounds mu in [" << config_.mu_min
       << ", " << config_.mu_max << "], xi in [" << config_.xi_min << ", " << config_.xi_max << "]";
    throw std::invalid_argument(os.str());
  }
  prior_mu_ = mu;
  prior_xi_ = xi;
  observations_.clear();
  rejected_ = 0;
  estimate_ = FrictionFit{};
  refit();
}

std::vector<std::string> FrictionEstimator::restore(double prior_mu, double prior_xi,
                                                    const std::vector<FrictionObservation>& observations) {
  reset(prior_mu, prior_xi);
  std::vector<std::string> skipped;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const std::string reason = problemWith(observations[i]);
    if (reason.empty()) {
      observations_.push_back(observations[i]);
    } else {
      skipped.push_back("observation " + formatNumber(i) + ": " + reason);
    }
  }
  if (!refit()) {
    // Not one fit from these: keep the prior alone rather than a failed estimate.
    skipped.push_back("the fit of the " + formatNumber(observations_.size()) +
                      " restored observation(s) failed; starting from the prior");
    observations_.clear();
    refit();
  }
  return skipped;
}

bool FrictionEstimator::refit() {
  const bool have_previous = estimate_.mu > 0.0 && estimate_.xi > 0.0;
  const double start_mu = have_previous ? estimate_.mu : prior_mu_;
  const double start_xi = have_previous ? estimate_.xi : prior_xi_;
  const bool previous_centre = config_.prior_centre == PriorCentre::kPreviousEstimate && have_previous;
  FrictionFit fit = fitFriction(observations_, config_, previous_centre ? start_mu : prior_mu_,
                                previous_centre ? start_xi : prior_xi_, start_mu, start_xi);
  if (fit.failed && have_previous) return false;
  estimate_ = std::move(fit);
  return !estimate_.failed;
}

}  // namespace baxter_pivoting
