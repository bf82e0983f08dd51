// The friction fit's residuals with Ceres (friction_fit.cpp, friction_residuals.cpp): the predicted
// angle against the observed one, differentiated exactly with Jets, the priors on ln mu and ln xi,
// and the problem built from them. Private to the core.
#pragma once

#include <ceres/ceres.h>

#include <array>
#include <memory>
#include <stdexcept>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/dynamics/release_model.h"
#include "baxter_pivoting/estimator/friction_config.h"
#include "baxter_pivoting/estimator/friction_observation.h"

namespace baxter_pivoting {
namespace friction_residuals {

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
StopProfile releaseOf(const FrictionObservation& obs, const FrictionEstimatorConfig& c);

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

/// sqrt(weight) / angle_sigma * `factor` (fingerNoiseFactor's, at the point the residuals are
/// weighted for): the scale of an observation's angle residual.
double residualScale(const FrictionObservation& obs, const FrictionEstimatorConfig& c, double factor);

/// fingerNoiseFactor of every observation at p = (ln mu, ln xi).
std::vector<double> noiseFactors(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c,
                                 const double* p);

/// The angle residuals with `loss` (scale `loss_scale`, rad) and the prior residuals toward
/// (centre_mu, centre_xi), over p. `factors`: each observation's fingerNoiseFactor (held fixed
/// during the solve).
std::unique_ptr<ceres::Problem> buildProblem(const std::vector<FrictionObservation>& observations,
                                             const FrictionEstimatorConfig& c, const std::vector<double>& factors,
                                             double centre_mu, double centre_xi, LossType loss, double loss_scale,
                                             double* p);

/// RMS of (predicted - observed) at (mu, xi); infinite when a prediction cannot be made.
double rmsResidual(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& c, double mu,
                   double xi);

}  // namespace friction_residuals
}  // namespace baxter_pivoting
