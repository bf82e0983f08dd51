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
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/dynamics/release_model.h"

namespace baxter_pivoting {

/// One executed pivot: the commanded action and where the tool came to rest.
struct FrictionObservation {
  double start_angle = 0.0;       ///< rad, measured before the attempt
  double initial_velocity = 0.0;  ///< rad/s, commanded theta_dot_0 (> 0)
  double finger_distance = 0.0;   ///< m, commanded d, in (0, d0)
  InPlaneGravity gravity;         ///< in-plane gravity during the attempt (g_p = 0: horizontal)
  double observed_angle = 0.0;    ///< rad, measured after the tool stopped (NaN = not measured)
  double weight = 1.0;            ///< relative weight of this observation (> 0)
  /// rad/s^2, the gripper's stop in stage 2 as the executor measured it (dynamics/release_model.h:
  /// of the tool-equivalent velocity); infinity: an instantaneous stop (the paper's model).
  double stop_deceleration = std::numeric_limits<double>::infinity();
  /// Of theta_dot_0 at the stop command, as measured (StopProfile's shares): the gripper's turn and
  /// the pivot point's motion along the tool. Both 0: the whole velocity across the tool.
  double stop_turn_share = 0.0;
  double stop_along_share = 0.0;
  /// Stage 1's ramp as the executor drove it (StopProfile::ramp_acceleration, rad/s^2: theta_dot_0
  /// over the ramp time) and the finger separation that gripped the tool meanwhile (m). Either 0:
  /// the grip taken to hold during the ramp.
  double ramp_acceleration = 0.0;
  double grip_distance = 0.0;
  /// rad, the tool's angle as measured in the cruise before the fingers opened (NaN: not measured):
  /// how far stage 1's ramp slipped it (FrictionEstimatorConfig::min_release_slip).
  double release_angle = std::numeric_limits<double>::quiet_NaN();

  /// The stop the prediction of this observation uses, with the fingers opening at `opening_speed`
  /// (m/s, FrictionEstimatorConfig::opening_speed) before it.
  StopProfile stop(double opening_speed = 0.0) const {
    return StopProfile::finite(stop_deceleration, stop_turn_share, stop_along_share, opening_speed)
        .withRamp(ramp_acceleration, grip_distance);
  }
};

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

/// The result of one fit.
struct FrictionFit {
  double mu = 0.0, xi = 0.0;
  std::array<double, 4> covariance{{0, 0, 0, 0}};  ///< of (mu, xi), row-major; prior included
  bool covariance_valid = false;
  double rms = 0.0;  ///< rad, RMS of (predicted - observed) over the used observations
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
};

/// Why the commanded part of an observation is invalid ("" = valid): NaN or infinite fields,
/// d outside (0, d0), theta_dot_0 <= 0, |g_p| > 9.81, weight < 0.
std::string invalidObservationReason(const FrictionObservation& obs, const ToolParameters& tool);
/// The same, and every check against what the configuration makes physically possible: theta_dot_0
/// above limits.max_initial_velocity, d outside the gripper's range, a start or observed angle
/// outside [limits.min_angle, limits.max_angle], an observed angle further from the start than the
/// tool can turn with zero friction within integration.max_time (the model's horizon), a weight
/// outside (0, limits.max_weight].
std::string invalidObservationReason(const FrictionObservation& obs, const FrictionEstimatorConfig& config);
/// The largest |observed - start| the model allows for `obs`: zero friction, the fastest speed
/// energy conservation permits under its gravity, for integration.max_time.
double maxZeroFrictionRotation(const FrictionObservation& obs, const FrictionEstimatorConfig& config);
/// Why a valid observation carries no usable information ("" = usable): the observed angle is
/// NaN, the tool did not move (|observed - start| < min_rotation) or moved backwards.
std::string rejectionReason(const FrictionObservation& obs, double min_rotation);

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

/// What the fit minimises at (mu, xi), up to a constant: the robust cost of the angle residuals,
/// weighted by the finger error at (mu, xi), plus their normaliser -sum ln(factor), plus the
/// prior's cost toward (centre_mu, centre_xi). Infinite where a prediction cannot be made.
double fitObjective(const std::vector<FrictionObservation>& observations, const FrictionEstimatorConfig& config,
                    double centre_mu, double centre_xi, double mu, double xi);

/// The stateful estimator behind the node: the accepted observations, the prior, the estimate.
class FrictionEstimator {
 public:
  enum class Verdict { kAccepted, kRejected, kInvalid };
  struct AddResult {
    Verdict verdict;
    std::string reason;  ///< why it was rejected or invalid; empty when accepted
  };

  /// Throws std::invalid_argument when the configuration is invalid.
  explicit FrictionEstimator(const FrictionEstimatorConfig& config);

  /// Validates `obs`; if usable, stores it and refits. An invalid observation changes nothing;
  /// a rejected one only increments the rejected count. A refit that fails (see
  /// FrictionFit::failed) drops the observation again and keeps the previous estimate: kRejected.
  AddResult add(const FrictionObservation& obs);
  /// Many observations with one refit (a replay): each is judged as by add(); the usable ones are
  /// stored together. One verdict per observation; if the refit fails, none is kept.
  std::vector<AddResult> addBatch(const std::vector<FrictionObservation>& observations);
  /// Why `obs` would be invalid or rejected ("" = usable), without changing anything.
  std::string problemWith(const FrictionObservation& obs) const;
  /// Forgets every observation; the estimate returns to the configured prior.
  void reset();
  /// Forgets every observation and makes (mu, xi) the new prior; throws std::invalid_argument
  /// (state unchanged) unless both are finite and inside the configured bounds.
  void reset(double mu, double xi);
  /// Restores stored observations and a prior (e.g. after a restart) with one fit; invalid or
  /// unusable ones are skipped and returned with their reasons.
  std::vector<std::string> restore(double prior_mu, double prior_xi, const std::vector<FrictionObservation>& observations);

  const FrictionFit& estimate() const { return estimate_; }
  const std::vector<FrictionObservation>& observations() const { return observations_; }
  std::size_t rejectedCount() const { return rejected_; }
  double priorMu() const { return prior_mu_; }
  double priorXi() const { return prior_xi_; }
  const FrictionEstimatorConfig& config() const { return config_; }

 private:
  /// Refits; returns false (estimate unchanged) when the fit failed.
  bool refit();

  FrictionEstimatorConfig config_;
  double prior_mu_, prior_xi_;
  std::vector<FrictionObservation> observations_;
  std::size_t rejected_ = 0;
  FrictionFit estimate_;
};

}  // namespace baxter_pivoting
