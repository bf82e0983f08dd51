// The stateful friction estimator used by the node: its observations, prior and estimate.
#include "baxter_pivoting/estimator/friction_estimator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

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

void FrictionEstimator::setFingerSigma(double sigma) {
  FrictionEstimatorConfig c = config_;
  c.finger_sigma = sigma;
  c.validate();
  if (c.finger_sigma == config_.finger_sigma) return;
  config_ = c;
  if (!observations_.empty()) refit();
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
