// The envelope's computation (envelope_computation.h): theta_dot_0_max against a one-joint arm whose
// answer is known in closed form, and against Baxter's kinematics (the tool radius, the joints'
// accelerations and the coupling shrink it; the table carries the stop's deceleration, split and ramp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/kinematics/envelope_computation.h"
#include "baxter_pivoting/kinematics/stage1_law.h"

#include "stage1_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::stage1_test;

TEST(VelocityEnvelopeLever, WristFlickLimitIsTheJointSpeedTimesLeverOverRadius) {
  const ArmKinematics arm = ArmKinematics::fromUrdf(lever(3.0), "base", "tip");
  const Stage1Setup setup = leverSetup();
  // A pure rotation at w gives the pivot point w L along r_perp and the gripper w: Eq. 7 then
  // gives theta_dot_0 = w (L + r) / r, so the joint's 2 rad/s allow 10 rad/s either way.
  const double expected = kJointSpeed * (kLever + kRadius) / kRadius;
  for (int dir : {1, -1}) {
    const EnvelopePoint p = maxInitialVelocity(arm, setup, 0.0, dir, 40.0, 0.001);
    EXPECT_NEAR(p.max_velocity, expected, 0.01) << dir;
    EXPECT_EQ(p.binding.limit, Stage1Limit::kJointVelocity);
    EXPECT_EQ(p.binding.joint, 0);
    EXPECT_EQ(describe(p.binding, arm), "the velocity limit of j binds");
    // At the limit: the joint at its URDF speed, the stop at 50 rad/s^2, Eq. 7 delivered.
    EXPECT_NEAR(std::abs(p.at_limit.peak_velocity[0]), kJointSpeed, 0.01);
    EXPECT_NEAR(p.at_limit.stop_time, kJointSpeed / 50.0, 0.001);
    EXPECT_NEAR(p.at_limit.delivered, dir * p.max_velocity, 0.01 * expected);
    // The ramp is the joint's: a cosine ramp to 2 rad/s peaking at 50 rad/s^2.
    EXPECT_NEAR(p.at_limit.ramp_time, 0.5 * M_PI * kJointSpeed / 50.0, 0.002);
  }
}

TEST(VelocityEnvelopeLever, TheTableKeepsTheRotationFractionThatDelivers) {
  // Only the fraction r / (L + r) = 0.2 is a pure rotation of the one joint; the others need a
  // pivot-point motion it cannot make (tracking), so the table's best is 0.2 at theta = 0.
  const ArmKinematics arm = ArmKinematics::fromUrdf(lever(3.0), "base", "tip");
  std::vector<EnvelopePoint> points;
  const VelocityEnvelope e = computeVelocityEnvelope(arm, leverSetup(), {0.0}, 40.0, &points, {0.1, 0.2, 0.3});
  ASSERT_TRUE(e.hasRotationFractions());
  EXPECT_DOUBLE_EQ(e.rotationFraction(0.0, 1.0, -1.0), 0.2);
  EXPECT_DOUBLE_EQ(e.rotationFraction(0.0, -1.0, -1.0), 0.2);
  EXPECT_NEAR(e.limit(0.0, 1.0), kJointSpeed * (kLever + kRadius) / kRadius, 0.01);
  EXPECT_DOUBLE_EQ(VelocityEnvelope({0.0}, {1.0}, {1.0}).rotationFraction(0.0, 1.0, 0.15), 0.15);  // none: fallback
  EXPECT_THROW(VelocityEnvelope({0.0}, {1.0}, {1.0}).setRotationFractions({1.5}, {0.1}), std::invalid_argument);
}

TEST(VelocityEnvelopeBaxter, ALongerToolGetsLessThetaDot) {
  // theta_dot_0 = v / r: the same joint speeds give a longer tool less angular velocity.
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxterUrdf(), "base", "left_gripper");
  const std::vector<double> angles{0.0, 0.4, 0.8};
  const VelocityEnvelope paper = computeVelocityEnvelope(arm, baxterSetup(0.084), angles);
  const VelocityEnvelope longer = computeVelocityEnvelope(arm, baxterSetup(0.12), angles);
  for (std::size_t i = 0; i < angles.size(); ++i) {
    EXPECT_LT(longer.maxPositive()[i], paper.maxPositive()[i]) << angles[i];
    EXPECT_LT(longer.maxNegative()[i], paper.maxNegative()[i]) << angles[i];
  }
}

TEST(VelocityEnvelopeBaxter, SlowerJointAccelerationsShrinkTheEnvelope) {
  // The old simulator's 10-20 rad/s^2: the ramp takes so long that the pivot point runs out of
  // room (max_distance) or a joint out of range well before its speed limit.
  // The executor's pivot-point ramp limits are left out, so that the joints set the ramp.
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxterUrdf(), "base", "left_gripper");
  Stage1Setup fast = baxterSetup(0.084);
  fast.stage1.max_linear_acceleration = fast.stage1.max_angular_acceleration = std::numeric_limits<double>::infinity();
  Stage1Setup slow = fast;
  slow.stage1.joint_accelerations = {10, 10, 10, 10, 20, 20, 20};
  const EnvelopePoint fast_p = maxInitialVelocity(arm, fast, 0.4, 1);
  const EnvelopePoint slow_p = maxInitialVelocity(arm, slow, 0.4, 1);
  EXPECT_LT(slow_p.max_velocity, fast_p.max_velocity);
  EXPECT_GT(slow_p.at_limit.ramp_time, fast_p.at_limit.ramp_time * slow_p.max_velocity / fast_p.max_velocity);
}

TEST(VelocityEnvelopeLever, TheTableCarriesTheStopsDecelerationAtAnySpeed) {
  // One joint stopping at its acceleration a from the speed theta_dot_0 needs: the stop takes
  // theta_dot_0 / (a (L + r) / r), so the equivalent deceleration a (L + r) / r is the table's.
  const ArmKinematics arm = ArmKinematics::fromUrdf(lever(3.0), "base", "tip");
  Stage1Setup setup = leverSetup();
  setup.stage1.joint_accelerations = {40.0};
  const VelocityEnvelope e = computeVelocityEnvelope(arm, setup, {0.0, 0.2});
  ASSERT_TRUE(e.hasStopDecelerations());
  for (double theta : {0.0, 0.2})
    for (double dir : {1.0, -1.0}) {
      const double beta = e.stopDeceleration(theta, dir, -1.0);
      const EnvelopePoint p = maxInitialVelocity(arm, setup, theta, static_cast<int>(dir));
      EXPECT_NEAR(beta, p.max_velocity / p.at_limit.stop_time, 1e-9);
      // At half the speed the stop takes half as long: the same deceleration.
      const Stage1Check half = checkStage1(arm, setup, theta, dir * p.max_velocity / 2);
      ASSERT_TRUE(half.feasible);
      EXPECT_NEAR(p.max_velocity / 2 / half.stop_time, beta, 0.02 * beta);
    }
  EXPECT_DOUBLE_EQ(VelocityEnvelope({0.0}, {1.0}, {1.0}).stopDeceleration(0.0, 1.0, 7.0), 7.0);  // none: fallback
  EXPECT_THROW(VelocityEnvelope({0.0}, {1.0}, {1.0}).setStopDecelerations({0.0}, {1.0}), std::invalid_argument);
}

TEST(VelocityEnvelopeBaxter, ARigidBodyCouplingNeedsMorePivotSpeedForTheSameThetaDot) {
  // omega = v . r_perp / L + omega_g with L = J / (m r) > r: the law asks the joints for more, and
  // what they then do, read back through the same coupling, is theta_dot_0.
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxterUrdf(), "base", "left_gripper");
  Stage1Setup eq7 = baxterSetup(0.084), rigid = baxterSetup(0.084);
  eq7.stage1.law = rigid.stage1.law = Stage1Law::kEq7;
  eq7.stage1.max_grip_torque = rigid.stage1.max_grip_torque = 0.028;
  rigid.coupling = InertialCoupling::kRigidBody;
  EXPECT_GT(rigid.couplingLength(), 1.3 * eq7.couplingLength());
  const EnvelopePoint a = maxInitialVelocity(arm, eq7, 0.3, 1), b = maxInitialVelocity(arm, rigid, 0.3, 1);
  EXPECT_LT(b.max_velocity, a.max_velocity);
  EXPECT_NEAR(b.at_limit.delivered, b.max_velocity, 0.02 * b.max_velocity);
}

TEST(VelocityEnvelopeBaxter, TheTableSplitsThetaDot0AsTheJointsMakeIt) {
  // Each entry's split is the one its stage 1 ends with (the executor logs the same from joint
  // states): across + turn = 1 of theta_dot_0, and it holds at other speeds (the joints scale).
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxterUrdf(), "base", "left_gripper");
  Stage1Setup eq7 = baxterEq7Setup(0.084);
  eq7.stage1.max_stop_time = 0.05;
  eq7.coupling = InertialCoupling::kRigidBody;
  const VelocityEnvelope e = computeVelocityEnvelope(arm, eq7, {0.0, 0.8});
  ASSERT_TRUE(e.hasStopShares());
  for (double theta : {0.0, 0.8})
    for (double dir : {1.0, -1.0}) {
      double turn = NAN, along = NAN;
      ASSERT_TRUE(e.stopShares(theta, dir, &turn, &along));
      const Stage1Check slower = checkStage1(arm, eq7, theta, 0.6 * dir * e.limit(theta, dir));
      ASSERT_TRUE(slower.feasible);
      EXPECT_NEAR(slower.turn_share, turn, 0.05) << theta << " " << dir;
      EXPECT_NEAR(slower.along_share, along, 0.1) << theta << " " << dir;
      // The split of the check itself, from its joints through the kinematics.
      const Eigen::Matrix<double, 6, 1> t = arm.jacobianAt(slower.stop_pose, eq7.tip_T_pivot) * slower.peak_velocity;
      const Eigen::Matrix3d r = (arm.forward(slower.stop_pose) * eq7.tip_T_pivot).linear().transpose();
      const Eigen::Vector3d lin = r * t.head<3>(), ang = r * t.tail<3>();
      EXPECT_NEAR(ang.z() / slower.delivered, slower.turn_share, 1e-9);
      EXPECT_NEAR((std::cos(theta) * lin.x() + std::sin(theta) * lin.y()) / eq7.couplingLength() / slower.delivered,
                  slower.along_share, 1e-9);
    }
}

TEST(VelocityEnvelopeBaxter, TheTablesRampIsTheStage1RampAtAnySpeed) {
  // theta_dot_0 over the ramp time, at the grip-torque bound J beta_r pi / 2 = max_grip_torque for
  // the paper tool, and the same at 60 % of the limit (every ramp limit scales with the speed).
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxterUrdf(), "base", "left_gripper");
  Stage1Setup eq7 = baxterEq7Setup(0.084);
  eq7.stage1.max_stop_time = 0.05;
  eq7.coupling = InertialCoupling::kRigidBody;
  eq7.tool_mass = 0.024;
  eq7.tool_inertia = 0.000057248;
  const VelocityEnvelope e = computeVelocityEnvelope(arm, eq7, {0.0, 0.8});
  ASSERT_TRUE(e.hasRampAccelerations());
  const double j = eq7.tool_inertia + eq7.tool_mass * 0.084 * 0.084;
  for (double theta : {0.0, 0.8})
    for (double dir : {1.0, -1.0}) {
      const double ramp = e.rampAcceleration(theta, dir, NAN);
      const double slower = 0.6 * e.limit(theta, dir);
      EXPECT_NEAR(slower / stage1RampTime(arm, eq7, theta, dir * slower), ramp, 1e-6 * ramp) << theta << " " << dir;
      EXPECT_NEAR(0.5 * M_PI * j * ramp, eq7.stage1.max_grip_torque, 1e-3 * eq7.stage1.max_grip_torque) << theta << " " << dir;
    }
}
