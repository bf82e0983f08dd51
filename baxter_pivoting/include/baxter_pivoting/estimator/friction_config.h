// The friction estimator's configuration, without ROS: the prior, the bounds, the losses, the noise
// model, and the limits an observation must respect (the fit: friction_fit.h).
#pragma once

#include <limits>
#include <string>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"

namespace baxter_pivoting {

/// What the configuration makes physically possible for an observation: anything outside is
/// refused (an absurd but finite value would otherwise drag the fit to a bound and keep it there).
/// The defaults check nothing beyond the tool itself; the node fills them from the shared
/// configuration (the planner's velocity grid and state range, the gripper's range).
struct ObservationLimits {
  /// rad/s: the largest credible |theta_dot_0| (the fastest commanded velocity with a margin).
  double max_initial_velocity = std::numeric_limits<double>::infinity();
  /// m: the gripper's range; d must also lie in (0, d0).
  double min_finger_distance = 0.0, max_finger_distance = std::numeric_limits<double>::infinity();
  /// rad: the range an angle (start or observed) can be measured in (the state range, widened).
  double min_angle = -std::numeric_limits<double>::infinity(), max_angle = std::numeric_limits<double>::infinity();
  /// The largest weight (weights are relative; a huge one would make one observation the fit).
  double max_weight = 1000.0;

  /// Throws std::invalid_argument naming the first bad limit.
  void validate() const;
};

/// Robust loss on the angle residuals.
enum class LossType { kNone, kHuber, kCauchy };
/// "none" | "huber" | "cauchy"; throws std::invalid_argument for anything else.
LossType parseLossType(const std::string& name);
const char* toString(LossType type);

/// Where the prior residuals pull the estimate.
enum class PriorCentre {
  kConfigured,        ///< the configured prior (or the one set by the last reset)
  kPreviousEstimate,  ///< the estimate before this update (a damped, step-wise update)
};
/// "prior" | "previous"; throws std::invalid_argument for anything else.
PriorCentre parsePriorCentre(const std::string& name);

struct FrictionEstimatorConfig {
  ToolParameters tool;
  double prior_mu = 0.00568;  ///< N m s/rad
  double prior_xi = 11.976;   ///< N
  /// Weight of the prior residuals w (ln p - ln p_prior), relative to angle residuals scaled by
  /// 1/angle_sigma: the prior acts like a measurement of ln mu and ln xi with standard deviation
  /// 1/prior_weight. Small (0.1 - 0.5) so that the data dominate as soon as they can.
  double prior_weight = 0.25;
  PriorCentre prior_centre = PriorCentre::kConfigured;
  /// The prior's tails: kNone is Gaussian; kCauchy (or kHuber) a heavy-tailed prior on the distance
  /// from the centre, scale 1 prior sd. A guess far from where the data put the friction (the paper's
  /// mu = 0.1, xi = 1, 2.5-3 sd away) then stops pulling: a Gaussian prior of this weight still biased
  /// the identified xi by -4 to -8 %. Near the centre, and along a direction the data leave free
  /// (held by the prior there either way), the two agree.
  LossType prior_loss = LossType::kNone;
  double mu_min = 1e-5, mu_max = 1.0;    ///< plausible bounds, N m s/rad
  double xi_min = 0.01, xi_max = 1000.0;  ///< plausible bounds, N
  LossType loss = LossType::kCauchy;
  double loss_scale = 0.05;   ///< rad: residuals beyond this count as outliers
  double angle_sigma = 0.02;  ///< rad, standard deviation of a measured angle
  /// m, the gripper's per-command finger-distance error (repeatability): the d the tool felt is the
  /// commanded one plus an unknown error of this sd, so each observation's angle carries
  /// |d theta_f / d d| finger_sigma more noise, large at a small squeeze (0.1 mm of the widest
  /// grip's 0.2 mm halves or doubles the Coulomb torque) and small at a firm one. Each residual is
  /// scaled by 1 / sqrt(angle_sigma^2 + (d theta_f / d d finger_sigma)^2) at the current estimate
  /// (the effective-variance method, re-evaluated between solves). 0: every observation alike.
  double finger_sigma = 0.0;
  int max_iterations = 50;    ///< Ceres iterations per fit
  double min_rotation = 0.005;  ///< rad: a smaller |observed - start| means the tool did not move
  /// A direction of (ln mu, ln xi) counts as unconstrained when the observations alone determine
  /// it only to a standard deviation above this (log units; 1.0 is a factor of e).
  double identifiability_log_sigma = 1.0;
  IntegrationOptions integration;  ///< for observations under gravity (numeric integrator)
  /// m/s the fingers open at before each stop (StopProfile::opening_speed: the executor's
  /// gripper/speed); 0: the tool held until the stop.
  double opening_speed = 0.0;
  /// Stage 1's ramp slip: an observation whose measured release angle lies more than
  /// `min_release_slip` (rad) from its start is predicted from that angle (the slip observed); one
  /// measured closer, as held. One without a measurement: with the slip modelled from the ramp it
  /// reports (FrictionObservation::ramp_acceleration) when `ramp_slip`, else as held. Modelled, the
  /// slip gives the fit a second minimum at low xi and mu from a far guess (docs/model.md).
  double min_release_slip = 0.01;
  bool ramp_slip = false;
  ObservationLimits limits;        ///< observations outside them are invalid

  /// Throws std::invalid_argument naming the first bad setting.
  void validate() const;
};

}  // namespace baxter_pivoting
