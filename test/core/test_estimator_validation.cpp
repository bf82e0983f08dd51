// Unit tests for the estimator's bookkeeping: invalid observations (clear error, nothing
// changes), rejected ones (counted, with a reason), resets, restore, configuration checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "baxter_pivoting/friction_estimator.h"

using namespace baxter_pivoting;
using Verdict = FrictionEstimator::Verdict;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

FrictionObservation goodObservation() {
  FrictionObservation o;
  o.start_angle = 0.0;
  o.initial_velocity = 21.0;
  o.finger_distance = 0.0171;
  // The paper's friction would give 0.554 rad.
  o.observed_angle = 0.55;
  return o;
}

FrictionEstimatorConfig config() {
  FrictionEstimatorConfig c;
  c.prior_mu = 0.1;
  c.prior_xi = 1.0;
  return c;
}

/// Adds `bad` to an estimator holding one good observation; checks nothing changed.
void expectInvalid(const FrictionObservation& bad, const std::string& fragment) {
  FrictionEstimator e(config());
  ASSERT_EQ(e.add(goodObservation()).verdict, Verdict::kAccepted);
  const FrictionFit before = e.estimate();
  const auto r = e.add(bad);
  EXPECT_EQ(r.verdict, Verdict::kInvalid) << r.reason;
  EXPECT_NE(r.reason.find(fragment), std::string::npos) << r.reason;
  EXPECT_EQ(e.observations().size(), 1u);
  EXPECT_EQ(e.rejectedCount(), 0u);
  EXPECT_EQ(e.estimate().mu, before.mu);
  EXPECT_EQ(e.estimate().xi, before.xi);
}
}  // namespace

TEST(FrictionEstimatorInput, NonFiniteCommandedFieldsAreInvalid) {
  auto o = goodObservation();
  o.start_angle = kNaN;
  expectInvalid(o, "start angle");
  o = goodObservation();
  o.initial_velocity = kInf;
  expectInvalid(o, "initial velocity");
  o = goodObservation();
  o.finger_distance = kNaN;
  expectInvalid(o, "finger distance");
  o = goodObservation();
  o.gravity.g_p = kNaN;
  expectInvalid(o, "gravity");
  o = goodObservation();
  o.gravity.direction = -kInf;
  expectInvalid(o, "gravity direction");
  o = goodObservation();
  o.weight = kNaN;
  expectInvalid(o, "weight");
  o = goodObservation();
  o.observed_angle = kInf;
  expectInvalid(o, "observed angle");
}

TEST(FrictionEstimatorInput, OutOfRangeCommandsAreInvalid) {
  auto o = goodObservation();
  o.finger_distance = 0.0189;  // = d0: no contact
  expectInvalid(o, "finger distance must lie in (0, d0");
  o.finger_distance = 0.0;
  expectInvalid(o, "finger distance must lie in (0, d0");
  o.finger_distance = -0.01;
  expectInvalid(o, "finger distance must lie in (0, d0");
  o = goodObservation();
  o.initial_velocity = 0.0;
  expectInvalid(o, "initial velocity must be > 0");
  o.initial_velocity = -3.0;
  expectInvalid(o, "initial velocity must be > 0");
  o = goodObservation();
  o.gravity.g_p = -12.0;
  expectInvalid(o, "9.81");
  o = goodObservation();
  o.weight = -1.0;
  expectInvalid(o, "weight must be >= 0");
}

TEST(FrictionEstimatorInput, UninformativeObservationsAreRejectedWithAReasonAndCounted) {
  FrictionEstimator e(config());
  ASSERT_EQ(e.add(goodObservation()).verdict, Verdict::kAccepted);
  const FrictionFit before = e.estimate();
  struct Case {
    double start, observed;
    const char* fragment;
  };
  const Case cases[] = {{0.0, kNaN, "NaN"}, {0.3, 0.301, "did not move"}, {0.3, 0.2, "moved backwards"}};
  std::size_t rejected = 0;
  for (const auto& c : cases) {
    auto o = goodObservation();
    o.start_angle = c.start;
    o.observed_angle = c.observed;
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

TEST(FrictionEstimatorConfig, InvalidSettingsAreNamed) {
  auto expectBad = [](FrictionEstimatorConfig c, const std::string& fragment) {
    try {
      FrictionEstimator e(c);
      ADD_FAILURE() << "accepted a config that should fail with " << fragment;
    } catch (const std::invalid_argument& ex) {
      EXPECT_NE(std::string(ex.what()).find(fragment), std::string::npos) << ex.what();
    }
  };
  auto c = config();
  c.prior_mu = 5.0;
  expectBad(c, "prior mu");
  c = config();
  c.mu_min = 0.0;
  expectBad(c, "mu lower bound");
  c = config();
  c.xi_min = 20;
  c.xi_max = 10;
  expectBad(c, "xi bounds");
  c = config();
  c.angle_sigma = 0.0;
  expectBad(c, "angle sigma");
  c = config();
  c.loss_scale = kNaN;
  expectBad(c, "loss scale");
  c = config();
  c.prior_weight = -1;
  expectBad(c, "prior weight");
  EXPECT_THROW(parseLossType("tukey"), std::invalid_argument);
  EXPECT_EQ(parseLossType("huber"), LossType::kHuber);
  EXPECT_THROW(parsePriorCentre("last"), std::invalid_argument);
}

