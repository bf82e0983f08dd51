// The friction fit (paper Eq. 10) with Ceres: the solve within the bounds, graduated robustness,
// the finger error's re-weighting, covariance, identifiability, and the plateau search (see
// friction_fit.h).
#include "baxter_pivoting/estimator/friction_fit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "friction_residuals.h"

namespace baxter_pivoting {

using namespace friction_residuals;

namespace {

/// How firmly the prior holds a direction the data leave unconstrained: as a measurement of that
/// coordinate with standard deviation 0.1 in ln units, against the data's > identifiability_log_sigma.
constexpr double kWeakDirectionWeight = 10.0;
/// Starts (ln units along the weak direction, from the first fit) of the fits that look for another
/// basin when the first leaves a direction free, and the objective a fit must gain to win.
constexpr double kPlateauStarts[] = {-4.0, -2.0, 2.0, 4.0};
constexpr double kPlateauMinGain = 1e-3;
/// How much the hold of a free direction (holdWeakDirection) may raise the fit's objective (cost
/// units: half a squared sd; 2 = one observation moved by 2 sd).
constexpr double kHoldMaxCost = 2.0;

/// Re-weightings of the finger error at most per fit, and the change of every factor that ends them.
constexpr int kMaxWeightingPasses = 10;
constexpr double kWeightTolerance = 1e-9;

double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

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
        new AngleResidual(obs, obs.tool(c.tool), c.integration, residualScale(obs, c, factors[i]), releaseOf(obs, c)));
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
  // The data's share of the fit's information (the prior's is prior_weight^2 per ln unit): what the
  // fit took from the residuals' degrees of freedom.
  const Eigen::Matrix2d prior = c.prior_weight * c.prior_weight * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d total = info + prior;
  fit->fitted_parameters = total.determinant() > 0.0 ? (info * total.inverse()).trace() : 0.0;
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

double clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

/// The data and the prior's centre every solve of one fit shares.
struct FitInputs {
  const std::vector<FrictionObservation>& observations;
  const FrictionEstimatorConfig& c;
  double centre_mu, centre_xi;
};

/// Graduated robustness: far from the solution every residual looks like an outlier to a Cauchy
/// loss of a few centiradians, which flattens the cost and stalls the solver. A first solve with
/// a 10x wider scale finds the basin; the configured loss then down-weights the observations that
/// still disagree. Back to `start` when that solve is not usable.
SolveOutcome solveWide(const FitInputs& in, const double* start, double* p, FrictionFit* fit) {
  SolveOutcome outcome;
  if (in.c.loss == LossType::kNone) return outcome;
  auto wide = buildProblem(in.observations, in.c, noiseFactors(in.observations, in.c, p), in.centre_mu, in.centre_xi,
                           in.c.loss, 10.0 * in.c.loss_scale, p);
  outcome = solve(*wide, in.c, p);
  fit->iterations += outcome.iterations;
  if (!outcome.usable) {
    p[0] = start[0];
    p[1] = start[1];
  }
  return outcome;
}

/// The finger error's share of each residual's sd depends on the estimate: weighted where the
/// last solve ended, then again from each solution until the weights stand still, so that the
/// fit is the same whichever start it came from (a restart's restore and the live updates).
/// Returns the last problem solved; `outcome` is the standing solution's.
std::unique_ptr<ceres::Problem> solveReweighted(const FitInputs& in, const double* start, double* p,
                                                std::vector<double>* factors, SolveOutcome* outcome, FrictionFit* fit) {
  std::unique_ptr<ceres::Problem> problem;
  const int passes = in.c.finger_sigma > 0.0 ? kMaxWeightingPasses : 1;
  for (int pass = 0; pass < passes; ++pass) {
    const double before[2] = {p[0], p[1]};
    const SolveOutcome previous = *outcome;
    const std::vector<double> next = noiseFactors(in.observations, in.c, p);
    if (pass > 0 && maxDifference(next, *factors) < kWeightTolerance) break;
    *factors = next;
    problem = buildProblem(in.observations, in.c, *factors, in.centre_mu, in.centre_xi, in.c.loss, in.c.loss_scale, p);
    *outcome = solve(*problem, in.c, p);
    fit->iterations += outcome->iterations;
    if (!outcome->usable) {
      p[0] = pass == 0 ? start[0] : before[0];
      p[1] = pass == 0 ? start[1] : before[1];
      if (pass > 0) *outcome = previous;  // the previous pass's solution stands
      break;
    }
  }
  return problem;
}

/// Along the direction the data leave unconstrained the fit wanders with their noise (data-only
/// sd above identifiability_log_sigma: two pivots at one finger distance moved it by a factor of 8
/// in mu and 3.5 in xi, and the next plan missed by 0.28 rad). The prior decides it: the same fit
/// with the prior's coordinate along that direction held. The data-determined combination stays
/// the data's; the verdict, the direction and the covariance stay those of the free fit (the
/// uncertainty along it is the data's, not the prior's). `fit` and `p` are left as they are when
/// the held fit is not usable.
void holdWeakDirection(const FitInputs& in, const std::vector<double>& factors, double* p, FrictionFit* fit) {
  double held[2] = {p[0], p[1]};
  auto problem =
      buildProblem(in.observations, in.c, factors, in.centre_mu, in.centre_xi, in.c.loss, in.c.loss_scale, held);
  auto* direction_prior = new DirectionPriorResidual(fit->weak_direction, std::log(in.centre_mu), std::log(in.centre_xi),
                                                     kWeakDirectionWeight);
  problem->AddResidualBlock(new ceres::AutoDiffCostFunction<DirectionPriorResidual, 1, 2>(direction_prior), nullptr, held);
  const SolveOutcome outcome = solve(*problem, in.c, held);
  fit->iterations += outcome.iterations;
  const double rms = outcome.usable ? rmsResidual(in.observations, in.c, std::exp(held[0]), std::exp(held[1]))
                                    : std::numeric_limits<double>::infinity();
  if (!(outcome.usable && std::isfinite(rms))) return;
  // The data must leave the direction free where the hold goes, not only at the free fit: a world
  // with no viscous friction (the MuJoCo world) leaves ln mu free below mu ~1e-4, and holding the
  // guess's mu 0.1 there (9 ln units away) costs the data more than the robust loss counts (its
  // pull saturates): the held fit missed landings by 1 rad. More than kHoldMaxCost of the fit's
  // own objective: the free fit stands.
  const double free_cost = fitObjective(in.observations, in.c, in.centre_mu, in.centre_xi, std::exp(p[0]), std::exp(p[1]));
  const double held_cost =
      fitObjective(in.observations, in.c, in.centre_mu, in.centre_xi, std::exp(held[0]), std::exp(held[1]));
  if (!(held_cost <= free_cost + kHoldMaxCost)) return;
  // The free fit's covariance in ln units, carried to the held point: scaled by diag(mu, xi).
  const double rm = std::exp(held[0] - p[0]), rx = std::exp(held[1] - p[1]);
  fit->covariance = {fit->covariance[0] * rm * rm, fit->covariance[1] * rm * rx, fit->covariance[2] * rm * rx,
                     fit->covariance[3] * rx * rx};
  p[0] = held[0];
  p[1] = held[1];
  fit->mu = std::exp(p[0]);
  fit->xi = std::exp(p[1]);
  fit->rms = rms;
  fit->converged = fit->converged && outcome.converged;
}

std::string fitMessage(const FrictionFit& fit, std::size_t observations) {
  std::ostringstream os;
  os.precision(4);
  if (observations == 0) {
    os << "no observations: the prior";
  } else if (fit.failed) {
    os << "fit of " << observations << " observation(s) failed (non-finite cost or residuals): mu " << fit.mu
       << ", xi " << fit.xi << " kept";
  } else {
    os << "fit of " << observations << " observation(s): mu " << fit.mu << ", xi " << fit.xi << ", rms " << fit.rms
       << " rad" << (fit.converged ? "" : " (not converged)");
    if (fit.noise_scale > 1.0)
      os << "; the residuals are " << fit.noise_scale << " x the believed noise, the covariance widened by it";
  }
  if (fit.rank_deficient && !fit.failed) {
    os << "; the observations leave " << describeDirection(fit.weak_direction) << " unconstrained (data-only sd "
       << fit.weak_direction_log_sigma << " in ln units), the prior decides it";
  }
  return os.str();
}

/// The fit of at least one observation from p (ln mu, ln xi), solved in place; `factors` end as
/// the last weighting's.
void fitObservations(const FitInputs& in, const double* start, double* p, std::vector<double>* factors,
                     FrictionFit* fit) {
  SolveOutcome outcome = solveWide(in, start, p, fit);
  const std::unique_ptr<ceres::Problem> problem = solveReweighted(in, start, p, factors, &outcome, fit);
  fit->converged = outcome.usable && outcome.converged;
  fit->failed = !outcome.usable;
  fit->mu = std::exp(p[0]);
  fit->xi = std::exp(p[1]);
  if (!fit->failed) computeCovariance(*problem, p, fit);
}

/// Each observation's residual at the fit over its believed sd (residualScale with its finger-noise
/// factor), capped at the robust loss's scale: an outlier the loss set aside does not widen the rest.
std::vector<double> normalisedResiduals(const std::vector<FrictionObservation>& observations,
                                        const FrictionEstimatorConfig& c, const std::vector<double>& factors,
                                        double mu, double xi) {
  std::vector<double> out;
  const double cap = c.loss == LossType::kNone ? std::numeric_limits<double>::infinity() : c.loss_scale / c.angle_sigma;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const FrictionObservation& obs = observations[i];
    try {
      const double e =
          predictedAngle(obs, obs.tool(c.tool), releaseOf(obs, c), c.integration, mu, xi, obs.finger_distance) - obs.observed_angle;
      out.push_back(std::min(std::abs(e * residualScale(obs, c, factors[i])), cap));
    } catch (const std::invalid_argument&) {
    }
  }
  return out;
}

/// The noise scale from the residuals; the covariance widened by its square when above 1.
void calibrateCovariance(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c,
                         const std::vector<double>& factors, FrictionFit* fit) {
  fit->noise_scale =
      noiseScale(normalisedResiduals(observations, c, factors, fit->mu, fit->xi), fit->fitted_parameters);
  if (!fit->covariance_valid || fit->noise_scale <= 1.0) return;
  const double widen = fit->noise_scale * fit->noise_scale;
  for (double& x : fit->covariance) x *= widen;
}

/// fitFriction from one start.
FrictionFit fitFrictionFrom(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c,
                            double centre_mu, double centre_xi, double start_mu, double start_xi) {
  const FitInputs in{observations, c, centre_mu, centre_xi};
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
    fitObservations(in, start, p, &factors, &fit);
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
  if (fit.rank_deficient && !fit.failed && !observations.empty()) holdWeakDirection(in, factors, p, &fit);
  if (!fit.failed && !observations.empty()) calibrateCovariance(observations, c, factors, &fit);
  fit.message = fitMessage(fit, observations.size());
  return fit;
}

}  // namespace

double noiseScale(const std::vector<double>& normalised, double fitted_parameters) {
  double sum = kNoisePriorObservations;
  for (double r : normalised) sum += r * r;
  const double dof = std::max(0.0, static_cast<double>(normalised.size()) - std::max(0.0, fitted_parameters));
  return std::sqrt(sum / (kNoisePriorObservations + dof));
}

double coulombOnlyXi(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c,
                     double centre_mu, double centre_xi) {
  if (observations.empty()) return centre_xi;
  const double lo = std::log(c.xi_min), hi = std::log(c.xi_max);
  constexpr int kSteps = 48;
  const double step = (hi - lo) / kSteps;
  auto cost = [&](double ln_xi) { return fitObjective(observations, c, centre_mu, centre_xi, c.mu_min, std::exp(ln_xi)); };
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kSteps; ++i) {
    const double v = cost(lo + i * step);
    if (v < best_cost) {
      best_cost = v;
      best = i;
    }
  }
  if (best < 0) return centre_xi;  // no finite prediction anywhere
  // Golden-section search between the best step's neighbours.
  double a = lo + std::max(best - 1, 0) * step, b = lo + std::min(best + 1, kSteps) * step;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = cost(x1), f2 = cost(x2);
  for (int i = 0; i < 30; ++i) {
    if (f1 <= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = cost(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = cost(x2);
    }
  }
  const double x = f1 <= f2 ? x1 : x2;
  return std::exp(std::min(f1, f2) <= best_cost ? x : lo + best * step);
}

FrictionFit fitFriction(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c,
                        double centre_mu, double centre_xi, double start_mu, double start_xi) {
  FrictionFit fit = fitFrictionFrom(observations, c, centre_mu, centre_xi, start_mu, start_xi);
  // Only a fit that leaves a direction free needs the Coulomb-only belief (the planner bounds by it
  // until the estimate is identified); it costs ~80 objective evaluations.
  if (fit.rank_deficient) fit.xi_coulomb_only = coulombOnlyXi(observations, c, centre_mu, centre_xi);
  if (!fit.rank_deficient || fit.failed || observations.size() < 2) return fit;
  // A direction the data seem to leave free may be a plateau, not the data's verdict: with xi far
  // too low the Coulomb term moves no angle, so ln xi has no gradient there and the fit stays where
  // the paper's guess (xi 1) put it, whatever the pivots at other grips say (mu 2x, xi 1.5x the
  // paper's: 3 pivots at 3 grips ended at xi -95 %, rms 0.022 rad against the world's 0.005).
  // Fits from starts along that direction find another basin if there is one; the likelier wins.
  double best = fitObjective(observations, c, centre_mu, centre_xi, fit.mu, fit.xi);
  const std::array<double, 2> w = fit.weak_direction;
  std::vector<std::pair<double, double>> starts;
  for (double k : kPlateauStarts) starts.emplace_back(fit.mu * std::exp(k * w[0]), fit.xi * std::exp(k * w[1]));
  // And from the Coulomb-only belief's xi, with the fit's mu and with mu at its bound: a first
  // pivot small enough to be safe (the planner's Coulomb bound) leaves the fit at a viscous
  // explanation (xi near the guess's 1), from which a faster pivot drives xi down its plateau to
  // the bound; that xi is 3 to 7 ln units from where the Coulomb-only belief puts it.
  starts.emplace_back(fit.mu, fit.xi_coulomb_only);
  starts.emplace_back(c.mu_min, fit.xi_coulomb_only);
  for (const auto& [mu, xi] : starts) {
    FrictionFit other = fitFrictionFrom(observations, c, centre_mu, centre_xi, mu, xi);
    if (other.failed) continue;
    const double objective = fitObjective(observations, c, centre_mu, centre_xi, other.mu, other.xi);
    if (objective < best - kPlateauMinGain) {
      best = objective;
      other.iterations += fit.iterations;
      other.xi_coulomb_only = other.rank_deficient ? fit.xi_coulomb_only : 0.0;
      fit = std::move(other);
    }
  }
  return fit;
}

}  // namespace baxter_pivoting
