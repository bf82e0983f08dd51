// Unit tests for the stateful friction estimator (friction_estimator.h): rejected observations
// counted with a reason, weights, resets, restore, a failed refit, and a batch with one refit.
#include <gtest/gtest.h>
#include <limits>

#include <algorithm>
#include <cmath>
#include <random>

#include "baxter_pivoting/estimator/friction_estimator.h"
#include "baxter_pivoting/testing/paper_action_grid.h"

#include "friction_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::friction_test;
using estimator_sim::GridAction;

namespace input_checks {
using Verdict = FrictionEstimator::Verdict;

TEST(FrictionEstimatorInput, UninformativeObservationsAreRejectedWithAReasonAndCounted) {
  FrictionEstimator e(config());
  ASSERT_EQ(e.add(goodObservation()).verdict, Verdict::kAccepted);
  const FrictionFit before = e.estimate();
  struct Case {
    double start, observed;
    const char* fragment;
  };
  const Case cases[] = {{0.0, kNaN, "NaN"}, {0.3, 0.301, "did not move"}, {0.3, 0.2, "moved backwards"},
                        {0.3, 0.5, "moved backwards"}};  // the last for a downward pivot (below)
  std::size_t rejected = 0;
  for (const auto& c : cases) {
    auto o = goodObservation();
    o.start_angle = c.start;
    o.observed_angle = c.observed;
    if (c.observed > c.start) o.initial_velocity = -o.initial_velocity;
    const auto r = e.add(o);
    EXPECT_EQ(r.verdict, Verdict::kRejected);
    EXPECT_NE(r.reason.find(c.fragment), std::string::npos) << r.reason;
    EXPECT_EQ(e.rejectedCount(), ++rejected);
    EXPECT_EQ(e.observations().size(), 1u);
    EXPECT_EQ(e.estimate().mu, before.mu);
    EXPECT_EQ(e.estimate().xi, before.xi);
  }
}

TEST(FrictionEstimatorInput, ZeroWeightMeansOne) {
  auto a = goodObservation();
  auto b = goodObservation();
  b.weight = 0.0;
  a.weight = 1.0;
  const auto c = config();
  const auto fa = fitFriction({a}, c, c.prior_mu, c.prior_xi, c.prior_mu, c.prior_xi);
  const auto fb = fitFriction({b}, c, c.prior_mu, c.prior_xi, c.prior_mu, c.prior_xi);
  EXPECT_DOUBLE_EQ(fa.mu, fb.mu);
  EXPECT_DOUBLE_EQ(fa.xi, fb.xi);
}

TEST(FrictionEstimatorInput, AHeavierWeightPullsTheFitTowardThatObservation) {
  // Two observations of one action that disagree: the weighted one wins.
  auto a = goodObservation();
  auto b = goodObservation();
  a.observed_angle = 0.50;
  b.observed_angle = 0.60;
  b.weight = 9.0;
  auto c = config();
  c.loss = LossType::kNone;
  const auto fit = fitFriction({a, b}, c, c.prior_mu, c.prior_xi, c.prior_mu, c.prior_xi);
  PivotModel<double> m;
  m.friction = FrictionParameters<double>::make(fit.mu, fit.xi);
  EXPECT_NEAR(simulate(m, 0.0, 21.0, 0.0171).final_angle, 0.59, 0.005);
}

TEST(FrictionEstimatorState, ResetReturnsToThePrior) {
  FrictionEstimator e(config());
  e.add(goodObservation());
  auto o = goodObservation();
  o.observed_angle = kNaN;
  e.add(o);
  ASSERT_NE(e.estimate().mu, 0.1);
  e.reset();
  EXPECT_EQ(e.observations().size(), 0u);
  EXPECT_EQ(e.rejectedCount(), 0u);
  EXPECT_DOUBLE_EQ(e.estimate().mu, 0.1);
  EXPECT_DOUBLE_EQ(e.estimate().xi, 1.0);
}

TEST(FrictionEstimatorState, ResetWithANewPriorUsesItAndABadOneChangesNothing) {
  FrictionEstimator e(config());
  e.reset(0.006, 12.0);
  EXPECT_DOUBLE_EQ(e.estimate().mu, 0.006);
  EXPECT_DOUBLE_EQ(e.estimate().xi, 12.0);
  EXPECT_DOUBLE_EQ(e.priorMu(), 0.006);
  e.add(goodObservation());
  const FrictionFit before = e.estimate();
  for (auto bad : {std::pair<double, double>{kNaN, 12.0}, {0.006, -1.0}, {0.0, 12.0}, {0.006, 1e6}, {2.0, 12.0}}) {
    EXPECT_THROW(e.reset(bad.first, bad.second), std::invalid_argument);
    EXPECT_EQ(e.observations().size(), 1u);
    EXPECT_EQ(e.estimate().mu, before.mu);
    EXPECT_DOUBLE_EQ(e.priorMu(), 0.006);
  }
}

TEST(FrictionEstimatorState, RestoreRefitsAndReportsSkippedObservations) {
  FrictionEstimator live(config());
  live.add(goodObservation());
  auto second = goodObservation();
  second.finger_distance = 0.0187;
  second.observed_angle = 0.77;
  live.add(second);

  auto bad = goodObservation();
  bad.finger_distance = 0.03;
  FrictionEstimator restored(config());
  const auto skipped = restored.restore(0.1, 1.0, {goodObservation(), bad, second});
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_NE(skipped[0].find("observation 1"), std::string::npos) << skipped[0];
  EXPECT_EQ(restored.observations().size(), 2u);
  EXPECT_NEAR(restored.estimate().mu, live.estimate().mu, 1e-6 * live.estimate().mu);
  EXPECT_NEAR(restored.estimate().xi, live.estimate().xi, 1e-4 * live.estimate().xi);
}

TEST(FrictionFitFailure, AFailedRefitLeavesThePreviousEstimateAndDropsTheObservation) {
  // Limits so wide that the absurd observation gets past validation to the fit itself.
  auto c = config();
  c.integration.max_time = 1e300;
  FrictionEstimator e(c);
  ASSERT_EQ(e.add(goodObservation()).verdict, Verdict::kAccepted);
  const FrictionFit before = e.estimate();
  ASSERT_TRUE(before.converged);
  auto o = goodObservation();
  o.observed_angle = 1e300;
  ASSERT_EQ(invalidObservationReason(o, c), "");
  const auto r = e.add(o);
  EXPECT_EQ(r.verdict, Verdict::kRejected);
  EXPECT_NE(r.reason.find("fit with it failed"), std::string::npos) << r.reason;
  EXPECT_EQ(e.observations().size(), 1u);
  EXPECT_EQ(e.estimate().mu, before.mu);
  EXPECT_EQ(e.estimate().xi, before.xi);
  EXPECT_TRUE(e.estimate().converged);
  EXPECT_TRUE(std::isfinite(e.estimate().rms));
  // The next good observation still refits normally.
  auto next = goodObservation();
  next.finger_distance = 0.0187;
  next.observed_angle = 0.77;
  EXPECT_EQ(e.add(next).verdict, Verdict::kAccepted);
  EXPECT_EQ(e.observations().size(), 2u);
}

TEST(FrictionEstimatorBatch, OneRefitForABatchWithAVerdictEach) {
  FrictionEstimator batch(limitedConfig()), single(limitedConfig());
  auto second = goodObservation();
  second.finger_distance = 0.0187;
  second.observed_angle = 0.77;
  auto absurd = goodObservation();
  absurd.initial_velocity = 1e6;
  auto still = goodObservation();
  still.observed_angle = 0.001;
  const auto results = batch.addBatch({goodObservation(), absurd, second, still});
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(results[0].verdict, Verdict::kAccepted);
  EXPECT_EQ(results[1].verdict, Verdict::kInvalid);
  EXPECT_EQ(results[2].verdict, Verdict::kAccepted);
  EXPECT_EQ(results[3].verdict, Verdict::kRejected);
  EXPECT_EQ(batch.observations().size(), 2u);
  EXPECT_EQ(batch.rejectedCount(), 1u);
  single.add(goodObservation());
  single.add(second);
  EXPECT_NEAR(batch.estimate().mu, single.estimate().mu, 1e-6 * single.estimate().mu);
  EXPECT_NEAR(batch.estimate().xi, single.estimate().xi, 1e-4 * single.estimate().xi);
}

}  // namespace input_checks

namespace finger_error {

TEST(FrictionEstimatorFingers, AFingerErrorTheGripperShowsWeighsEveryObservationAtOnce) {
  // The gripper's rests show fingers three times less repeatable than configured: the estimator
  // refits with it, and xi's uncertainty grows with it; an invalid value changes nothing.
  FrictionEstimatorConfig c = config();
  c.finger_sigma = 1e-4;
  FrictionEstimator e(c);
  for (const FrictionObservation& o : spreadObservations(1)) e.add(o);
  const FrictionFit believed = e.estimate();
  ASSERT_TRUE(believed.covariance_valid);
  e.setFingerSigma(3e-4);
  EXPECT_DOUBLE_EQ(e.config().finger_sigma, 3e-4);
  ASSERT_TRUE(e.estimate().covariance_valid);
  EXPECT_GT(e.estimate().covariance[3], believed.covariance[3]);
  EXPECT_EQ(e.observations().size(), believed.observations_used);
  EXPECT_THROW(e.setFingerSigma(-1.0), std::invalid_argument);
  EXPECT_DOUBLE_EQ(e.config().finger_sigma, 3e-4);
  // Back to the configured value: the same fit as before.
  e.setFingerSigma(1e-4);
  EXPECT_NEAR(e.estimate().xi, believed.xi, 1e-3 * believed.xi);
}

}  // namespace finger_error
