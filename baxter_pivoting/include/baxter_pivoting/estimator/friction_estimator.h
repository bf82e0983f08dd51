// On-line estimation of the pivot friction (paper Sec. IV-C), without ROS: the stateful estimator
// behind the node. It judges each observation (friction_observation.h), keeps the usable ones and
// refits mu and xi to them (friction_fit.h) with the configured prior (friction_config.h).
//
// ROS-free: the node (src/nodes/friction_estimator/) only translates messages.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "baxter_pivoting/estimator/friction_config.h"
#include "baxter_pivoting/estimator/friction_fit.h"
#include "baxter_pivoting/estimator/friction_observation.h"

namespace baxter_pivoting {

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

  /// The finger error per go to believe from now on (m; the gripper's rests may show a larger one
  /// than configured): every observation is weighed with it, refitted at once.
  void setFingerSigma(double sigma);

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
