// Unit tests for the checks of an observation (friction_observation.h), through the estimator:
// invalid commanded fields, and physically impossible observations refused against the configured
// limits, the estimate unmoved.
#include <gtest/gtest.h>
#include <limits>

#include <algorithm>
#include <cmath>
#include <random>

#include "baxter_pivoting/estimator/friction_estimator.h"
#include "baxter_pivoting/estimator/friction_observation.h"
#include "baxter_pivoting/testing/paper_action_grid.h"

#include "friction_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::friction_test;
using estimator_sim::GridAction;

namespace input_checks {
using Verdict = FrictionEstimator::Verdict;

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
  expectInvalid(o, "initial velocity must not be 0");
  o.initial_velocity = -3.0;  // a downward pivot: valid (FrictionFit.DownwardPivots...)
  EXPECT_EQ(invalidObservationReason(o, ToolParameters{}), "");
  o = goodObservation();
  o.gravity.g_p = -12.0;
  expectInvalid(o, "9.81");
  o = goodObservation();
  o.weight = -1.0;
  expectInvalid(o, "weight must be >= 0");
}

TEST(FrictionEstimatorLimits, AVelocityAboveTheConfiguredLimitIsRefused) {
  auto o = goodObservation();
  o.initial_velocity = 1e6;
  expectRefused(limitedConfig(), o, "exceeds the configured limit 22.5 rad/s");
  o.initial_velocity = 22.6;
  expectRefused(limitedConfig(), o, "exceeds the configured limit");
  o.initial_velocity = -22.6;  // the limit is on |theta_dot_0|: a downward pivot as fast is refused too
  o.observed_angle = -0.55;
  expectRefused(limitedConfig(), o, "exceeds the configured limit");
}

TEST(FrictionEstimatorLimits, AFingerDistanceOutsideTheGrippersRangeIsRefused) {
  auto o = goodObservation();
  o.finger_distance = 0.0155;  // inside (0, d0) but narrower than the closed gripper
  expectRefused(limitedConfig(), o, "outside the gripper's range");
}

TEST(FrictionEstimatorLimits, AnglesOutsideTheStateRangeAreRefused) {
  auto o = goodObservation();
  o.observed_angle = 1e300;
  expectRefused(limitedConfig(), o, "observed angle 1e+300 rad is outside the measurable range");
  o.observed_angle = 1000.0;
  expectRefused(limitedConfig(), o, "outside the measurable range");
  o = goodObservation();
  o.start_angle = -3.0;
  expectRefused(limitedConfig(), o, "start angle -3 rad is outside");
}

TEST(FrictionEstimatorLimits, AnAngleFurtherThanZeroFrictionAllowsIsRefusedEvenWithoutAnAngleRange) {
  auto c = config();  // no angle range configured: the physics bound alone
  auto o = goodObservation();
  o.initial_velocity = 0.05;  // 0.05 rad/s for at most 10 s: 0.5 rad at zero friction
  o.observed_angle = 0.6;
  EXPECT_NEAR(maxZeroFrictionRotation(o, c), 0.5, 1e-12);
  expectRefused(c, o, "with zero friction");
  o.initial_velocity = 21.0;
  o.observed_angle = 1000.0;  // the case: 1000 rad after a 21 rad/s pivot
  expectRefused(c, o, "with zero friction");
  // Under gravity the tool may gain speed: the bound grows, so a swing is not refused.
  o.gravity.g_p = -9.81;
  o.initial_velocity = 0.05;
  o.observed_angle = 0.6;
  EXPECT_GT(maxZeroFrictionRotation(o, c), 0.6);
  EXPECT_EQ(invalidObservationReason(o, c), "");
}

TEST(FrictionEstimatorLimits, AWeightOutsideZeroToMaxIsRefused) {
  auto o = goodObservation();
  o.weight = 1e300;
  expectRefused(limitedConfig(), o, "weight must lie in (0, 100]");
  o.weight = 0.0;  // the core takes weights as given; only the node's message maps 0 to 1
  expectRefused(limitedConfig(), o, "weight must lie in (0, 100]");
  o.weight = 100.0;
  FrictionEstimator e(limitedConfig());
  EXPECT_EQ(e.add(o).verdict, Verdict::kAccepted);
}

}  // namespace input_checks
