// On-line estimation of the pivot friction (paper §IV-C, Eq. 10): fit mu and xi to observed
// pivots by minimising the squared difference between the predicted final angle (the dynamics
// core, differentiated exactly with Ceres Jets) and the observed one.
//
// Why a prior, logarithms and a robust loss:
// - one observation (or several of the same action) constrains only one combination of mu and
//   xi; a weak prior on ln mu, ln xi makes every fit well posed, so the very first attempt already
//   gives a useful update instead of a rank-deficient solve;
// - mu and xi differ by four orders of magnitude and must stay positive; in ln mu, ln xi the
//   problem is well scaled and a start 100x off (the paper's mu = 0.1, xi = 1) converges;
// - a misread tag angle must not wreck the estimate: a Cauchy (or Huber) loss bounds its pull.
//
// ROS-free: the node (src/nodes/friction_estimator/) only translates messages.
//
// The fit's configuration is friction_config.h, its observations friction_observation.h, the
// stateful estimator that refits with every accepted observation friction_estimator.h.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "baxter_pivoting/estimator/friction_config.h"
#include "baxter_pivoting/estimator/friction_observation.h"

namespace baxter_pivoting {

/// The result of one fit.
struct FrictionFit {
  double mu = 0.0, xi = 0.0;
  std::array<double, 4> covariance{{0, 0, 0, 0}};  ///< of (mu, xi), row-major; prior included
  bool covariance_valid = false;
  double rms = 0.0;  ///< rad, RMS of (predicted - observed) over the used observations
  /// The residuals' noise over the one believed (angle_sigma and finger_sigma), estimated from the
  /// fit's own residuals with the belief as a prior worth kNoisePriorObservations observations;
  /// the covariance is widened by its square when it exceeds 1 (never narrowed). 1: as believed.
  double noise_scale = 1.0;
  /// The parameters the observations fit, out of the 2 (the trace of their share of the fit's
  /// information against the prior's): residuals that many degrees of freedom smaller than the noise.
  double fitted_parameters = 0.0;
  std::size_t observations_used = 0;
  bool converged = false;  ///< Ceres reported convergence with a finite cost (or nothing to fit)
  bool failed = false;     ///< no usable solution (non-finite cost or RMS): the start was returned
  int iterations = 0;      ///< Ceres iterations (0 without observations)
  /// Whether the observations alone leave a direction of (ln mu, ln xi) unconstrained (see
  /// identifiability_log_sigma); then the prior decides along `weak_direction` (unit vector).
  bool rank_deficient = true;
  std::array<double, 2> weak_direction{{0, 0}};
  double weak_direction_log_sigma = 0.0;  ///< data-only standard deviation along it (inf: none)
  std::string message;  ///< human-readable summary, naming the unconstrained direction if any
  /// N: the Coulomb-only belief, the xi that explains the observations best with mu at its lower
  /// bound (coulombOnlyXi); the prior's xi without observations; 0 (not computed) for a fit that
  /// leaves no direction free (identified). With the data's xi it predicts
  /// the largest landing any mu consistent with them gives for a faster or wider pivot: the planner
  /// keeps a not yet identified estimate's first steps measurable under it (setCoulombBound).
  double xi_coulomb_only = 0.0;
};

/// How many observations the believed noise (angle_sigma, finger_sigma) is worth against the
/// residuals when FrictionFit::noise_scale is estimated: a few, so that a handful of residuals larger
/// than believed widens the covariance, while one unlucky residual does not.
constexpr double kNoisePriorObservations = 3.0;

/// The noise scale of `normalised` residuals (each (predicted - observed) / its believed sd, capped
/// at the outlier scale) of a fit of `fitted_parameters` parameters: sqrt((k0 + sum r^2) / (k0 + n - p))
/// with k0 = kNoisePriorObservations. A fit's residuals are smaller than the noise by the parameters
/// it fitted to them: n - p of them carry the noise (one observation fitted exactly carries none).
double noiseScale(const std::vector<double>& normalised, double fitted_parameters = 0.0);

/// angle_sigma / (the observation's whole sd): 1 without finger_sigma, less where the finger error
/// moves the predicted angle (FrictionEstimatorConfig::finger_sigma), at (mu, xi). 1 when the
/// prediction cannot be made there.
double fingerNoiseFactor(const FrictionObservation& obs, const FrictionEstimatorConfig& config, double mu, double xi);

/// One weighted least-squares fit of (mu, xi) to `observations` (all assumed usable), with prior
/// residuals toward (centre_mu, centre_xi), starting from (start_mu, start_xi). Never returns a
/// non-finite or non-positive coefficient: if Ceres fails, or the final cost or RMS is not finite,
/// the start is returned, with converged = false and failed = true. When that fit leaves a
/// direction free with two or more observations (a plateau: xi far too low moves no angle), fits
/// from starts 2 and 4 ln units along it either way are tried too, and the one with the lowest
/// fitObjective is returned.
FrictionFit fitFriction(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& config,
                        double centre_mu, double centre_xi, double start_mu, double start_xi);

/// The Coulomb-only belief's xi: fitObjective minimised over ln xi alone with mu = config.mu_min
/// (a scan of [xi_min, xi_max] in 48 steps, then golden-section search in the best step's two
/// neighbours). `centre_xi` without observations.
double coulombOnlyXi(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& config,
                     double centre_mu, double centre_xi);

/// What the fit minimises at (mu, xi), up to a constant: the robust cost of the angle residuals,
/// weighted by the finger error at (mu, xi), plus their normaliser -sum ln(factor), plus the
/// prior's cost toward (centre_mu, centre_xi). Infinite where a prediction cannot be made.
double fitObjective(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& config,
                    double centre_mu, double centre_xi, double mu, double xi);

}  // namespace baxter_pivoting
