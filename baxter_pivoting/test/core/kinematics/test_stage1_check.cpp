// Stage 1's check on the model (stage1_check.h): the braking distance of the stop, and which limit
// binds (a position limit in its direction only, a twist the arm cannot make, a slow stop, the
// binding joint at its URDF limit), against a one-joint arm and Baxter's kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/kinematics/envelope_computation.h"
#include "baxter_pivoting/kinematics/stage1_check.h"

#include "stage1_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::stage1_test;

TEST(RestAfterStop, EachJointTravelsItsBrakingDistance) {
  const Eigen::VectorXd q = Eigen::Vector2d(1.0, -1.0), v = Eigen::Vector2d(2.0, -4.0);
  const Eigen::VectorXd r = restAfterStop(q, v, {10.0, 20.0});
  EXPECT_NEAR(r[0], 1.0 + 4.0 / 20.0, 1e-12);
  EXPECT_NEAR(r[1], -1.0 - 16.0 / 40.0, 1e-12);
}

TEST(VelocityEnvelopeLever, PositionLimitBindsInItsDirectionOnly) {
  // The joint may turn only 0.12 rad positive: towards +theta the travel (and the horizon)
  // binds long before the speed; towards -theta (joint negative) the speed still does.
  const ArmKinematics arm = ArmKinematics::fromUrdf(lever(0.12), "base", "tip");
  const Stage1Setup setup = leverSetup();
  const EnvelopePoint up = maxInitialVelocity(arm, setup, 0.0, 1);
  const EnvelopePoint down = maxInitialVelocity(arm, setup, 0.0, -1);
  EXPECT_EQ(up.binding.limit, Stage1Limit::kJointPosition);
  EXPECT_LT(up.max_velocity, 0.9 * down.max_velocity);
  EXPECT_EQ(down.binding.limit, Stage1Limit::kJointVelocity);
  // At up's limit the motion really fits: stage 1 plus the stop end inside the joint's range.
  EXPECT_TRUE(checkStage1(arm, setup, 0.0, up.max_velocity).feasible);
  EXPECT_FALSE(checkStage1(arm, setup, 0.0, up.max_velocity + 0.05).feasible);
}

TEST(VelocityEnvelopeLever, ATwistTheArmCannotMakeIsNotDeliverable) {
  // At theta = 1 the tool is across the lever: a one-joint arm cannot move the pivot point along
  // r_perp with the gripper's rotation in the fixed ratio, so nothing but a crawl is deliverable.
  const ArmKinematics arm = ArmKinematics::fromUrdf(lever(3.0), "base", "tip");
  const EnvelopePoint p = maxInitialVelocity(arm, leverSetup(), 1.0, 1);
  EXPECT_EQ(p.binding.limit, Stage1Limit::kTracking);
}

TEST(VelocityEnvelopeLever, ASlowStopBindsBeforeTheJointSpeed) {
  // At 50 rad/s^2 the joint needs w / 50 s to stop: a 0.02 s budget allows w = 1 rad/s, half its
  // speed limit, so theta_dot_0 = 1 (L + r) / r = 5 rad/s.
  const ArmKinematics arm = ArmKinematics::fromUrdf(lever(3.0), "base", "tip");
  Stage1Setup setup = leverSetup();
  setup.stage1.max_stop_time = 0.02;
  const EnvelopePoint p = maxInitialVelocity(arm, setup, 0.0, 1, 40.0, 0.001);
  EXPECT_NEAR(p.max_velocity, 1.0 * (kLever + kRadius) / kRadius, 0.01);
  EXPECT_EQ(p.binding.limit, Stage1Limit::kStopTime);
  EXPECT_EQ(p.binding.joint, 0);
  EXPECT_NE(describe(p.binding, arm).find("stop would take"), std::string::npos) << describe(p.binding, arm);
  EXPECT_EQ(describe(p.at_limit, arm), "deliverable");
  EXPECT_LE(p.at_limit.stop_time, 0.02);
}

TEST(VelocityEnvelopeLever, BadInputThrows) {
  const ArmKinematics arm = ArmKinematics::fromUrdf(lever(3.0), "base", "tip");
  Stage1Setup s = leverSetup();
  EXPECT_THROW(maxInitialVelocity(arm, s, 0.0, 0), std::invalid_argument);
  EXPECT_THROW(checkStage1(arm, s, NAN, 1.0), std::invalid_argument);
  s.stage1.joint_accelerations = {50.0, 50.0};
  EXPECT_THROW(checkStage1(arm, s, 0.0, 1.0), std::invalid_argument);
  s = leverSetup();
  s.start_pose = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(checkStage1(arm, s, 0.0, 1.0), std::invalid_argument);
}

// ---- Against Baxter's kinematics ------------------------------------------------------------------
TEST(VelocityEnvelopeBaxter, TheBindingJointIsAtItsUrdfLimitAndTheToolGetsEq7) {
  ASSERT_FALSE(baxterUrdf().empty());
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxterUrdf(), "base", "left_gripper");
  const Stage1Setup setup = baxterSetup(0.084);
  for (double theta : {0.3, 0.8}) {
    for (int dir : {1, -1}) {
      const EnvelopePoint p = maxInitialVelocity(arm, setup, theta, dir);
      ASSERT_GT(p.max_velocity, 1.0) << theta << " " << dir;
      EXPECT_TRUE(checkStage1(arm, setup, theta, dir * p.max_velocity).feasible);
      EXPECT_FALSE(checkStage1(arm, setup, theta, dir * (p.max_velocity + 0.1)).feasible);
      // What the joints do at the limit, mapped back through the Jacobian, is Eq. 7's theta_dot_0.
      EXPECT_NEAR(p.at_limit.delivered, dir * p.max_velocity, 0.02 * p.max_velocity);
      if (p.binding.limit == Stage1Limit::kJointVelocity) {
        const int j = p.binding.joint;
        ASSERT_GE(j, 0);
        EXPECT_NEAR(std::abs(p.at_limit.peak_velocity[j]), arm.limits()[static_cast<std::size_t>(j)].velocity,
                    0.02 * arm.limits()[static_cast<std::size_t>(j)].velocity)
            << arm.jointNames()[static_cast<std::size_t>(j)];
      }
      // No joint is over its limit at the edge of the envelope.
      for (int i = 0; i < 7; ++i)
        EXPECT_LE(std::abs(p.at_limit.peak_velocity[i]), arm.limits()[static_cast<std::size_t>(i)].velocity * (1 + 1e-9));
    }
  }
}
