// Unit tests for the friction fit's residual weighting (fingerNoiseFactor, friction_fit.h): the
// finger error weighs least where it moves the angle most.
#include <gtest/gtest.h>
#include <limits>

#include <algorithm>
#include <cmath>
#include <random>

#include "baxter_pivoting/estimator/friction_fit.h"
#include "baxter_pivoting/testing/paper_action_grid.h"

#include "friction_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::friction_test;
using estimator_sim::GridAction;

TEST(FrictionFit, TheFingerErrorWeighsLeastWhereItMovesTheAngleMost) {
  // The effective variance of each observation: angle_sigma alone without finger_sigma; with the
  // gripper's 0.1 mm, a pivot at the widest grip (0.2 mm squeeze: the error halves or doubles the
  // Coulomb torque) counts for less than one at a firm grip, and the factor is what the slope of
  // the final angle over d says (checked against a wider finite difference).
  FrictionEstimatorConfig c = wrongPriorConfig();
  FrictionObservation wide, firm;
  wide.initial_velocity = 12.0;
  wide.finger_distance = 0.0187;
  firm.initial_velocity = 21.0;
  firm.finger_distance = 0.0171;
  EXPECT_EQ(fingerNoiseFactor(wide, c, kTrueMu, kTrueXi), 1.0);
  c.finger_sigma = 1e-4;
  const double f_wide = fingerNoiseFactor(wide, c, kTrueMu, kTrueXi), f_firm = fingerNoiseFactor(firm, c, kTrueMu, kTrueXi);
  EXPECT_LT(f_wide, 0.8);
  EXPECT_GT(f_firm, f_wide + 0.05);
  EXPECT_LE(f_firm, 1.0);
  const auto truth = estimator_sim::modelWith(ToolParameters{}, kTrueMu, kTrueXi, {});
  const double slope = (simulate(truth, 0.0, 12.0, 0.01875).final_angle - simulate(truth, 0.0, 12.0, 0.01865).final_angle) / 1e-4;
  const double expected = c.angle_sigma / std::hypot(c.angle_sigma, slope * c.finger_sigma);
  EXPECT_NEAR(f_wide, expected, 0.02 * expected);
  // At first contact (no squeeze to differentiate over) the observation is taken as it is.
  wide.finger_distance = ToolParameters{}.d0;
  EXPECT_EQ(fingerNoiseFactor(wide, c, kTrueMu, kTrueXi), 1.0);
  c.finger_sigma = -1e-4;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}
