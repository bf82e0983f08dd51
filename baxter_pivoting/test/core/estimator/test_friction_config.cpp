// Unit tests for the estimator's configuration checks (friction_config.h): invalid settings and
// limits are named.
#include <gtest/gtest.h>
#include <limits>

#include <algorithm>
#include <cmath>
#include <random>

#include "baxter_pivoting/estimator/friction_config.h"
#include "baxter_pivoting/estimator/friction_estimator.h"
#include "baxter_pivoting/testing/paper_action_grid.h"

#include "friction_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::friction_test;
using estimator_sim::GridAction;

namespace input_checks {
using Verdict = FrictionEstimator::Verdict;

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

TEST(FrictionEstimatorLimits, InvalidLimitsAreNamed) {
  auto c = config();
  c.limits.max_initial_velocity = 0.0;
  EXPECT_THROW(FrictionEstimator{c}, std::invalid_argument);
  c = config();
  c.limits.min_angle = 2.0;
  c.limits.max_angle = 1.0;
  EXPECT_THROW(FrictionEstimator{c}, std::invalid_argument);
  c = config();
  c.limits.max_weight = kInf;
  EXPECT_THROW(FrictionEstimator{c}, std::invalid_argument);
}

}  // namespace input_checks
