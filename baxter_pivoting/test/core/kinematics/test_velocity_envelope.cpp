// The velocity envelope: the table (conservative between angles, a plan exactly at the limit
// passes), theta_dot_0_max against a one-joint arm whose answer is known in closed form, against
// Baxter's kinematics (the binding joint really is at its URDF limit, the tool radius shrinks the
// envelope), and the planner planning within it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"
#include "baxter_pivoting/planner/pivot_planner.h"
#include "baxter_pivoting/testing/baxter_arm.h"

using namespace baxter_pivoting;

namespace {

using baxter_pivoting::testing::baxterUrdf;

// One revolute joint about base z (velocity limit 2 rad/s, position +-`limit`), the tip 0.4 m
// along the link's x: the pivot frame is the tip frame, so the tool at theta = 0 points along the
// lever and a pure joint rotation is exactly a stage-1 motion with rotation fraction r / (L + r).
std::string lever(double upper) {
  return R"(<?xml version="1.0"?><robot name="lever"><link name="base"/><link name="arm"/><link name="tip"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper=")" + std::to_string(upper) + R"(" velocity="2" effort="10"/></joint>
  <joint name="t" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="0.4 0 0"/></joint></robot>)";
}

constexpr double kLever = 0.4, kRadius = 0.1, kJointSpeed = 2.0;

Stage1Setup leverSetup() {
  Stage1Setup s;
  s.start_pose = Eigen::VectorXd::Zero(1);
  s.tool_radius = kRadius;
  s.stage1.rotation_fraction = kRadius / (kLever + kRadius);
  s.stage1.damping = 1e-4;
  s.stage1.joint_accelerations = {50.0};
  return s;
}

// config/executor.yaml's stage 1 with config/robot.yaml's joint acceleration limits.
Stage1Setup baxterSetup(double radius) {
  return baxter_pivoting::testing::executorStage1Setup(radius, {20, 60, 30, 50, 450, 245, 450});
}

// The same by config/robot.yaml's envelope law (eq7, the grip-torque ramp).
Stage1Setup baxterEq7Setup(double radius) {
  return baxter_pivoting::testing::executorEq7Stage1Setup(radius, {20, 60, 30, 50, 450, 245, 450});
}

}  // namespace

// ---- The table ------------------------------------------------------------------------------------
TEST(RestAfterStop, EachJointTravelsItsBrakingDistance) {
  const Eigen::VectorXd q = Eigen::Vector2d(1.0, -1.0), v = Eigen::Vector2d(2.0, -4.0);
  const Eigen::VectorXd r = restAfterStop(q, v, {10.0, 20.0});
  EXPECT_NEAR(r[0], 1.0 + 4.0 / 20.0, 1e-12);
  EXPECT_NEAR(r[1], -1.0 - 16.0 / 40.0, 1e-12);
}

TEST(VelocityEnvelopeTable, ConservativeBetweenAnglesAndEndValuesBeyond) {
  const VelocityEnvelope e({0.0, 0.5, 1.0}, {20.0, 15.0, 10.0}, {12.0, 14.0, 9.0});
  EXPECT_DOUBLE_EQ(e.limit(0.0, 1.0), 20.0);
  EXPECT_DOUBLE_EQ(e.limit(0.5, 1.0), 15.0);
  EXPECT_DOUBLE_EQ(e.limit(0.25, 1.0), 15.0);   // the smaller neighbour
  EXPECT_DOUBLE_EQ(e.limit(0.25, -1.0), 12.0);  // the other direction's table
  EXPECT_DOUBLE_EQ(e.limit(-0.3, 1.0), 20.0);
  EXPECT_DOUBLE_EQ(e.limit(1.7, -1.0), 9.0);
  EXPECT_DOUBLE_EQ(e.minimum(1.0), 10.0);
  EXPECT_DOUBLE_EQ(e.minimum(-1.0), 9.0);
}

TEST(VelocityEnvelopeTable, APlanExactlyAtTheLimitIsDeliverable) {
  // Issue 13: "asked for 21 rad/s but the arm delivers at most 21 rad/s".
  const VelocityEnvelope e({0.0, 1.0}, {21.0, 21.0}, {21.0, 21.0});
  EXPECT_TRUE(e.allows(0.3, 21.0));
  EXPECT_TRUE(e.allows(0.3, -21.0));
  EXPECT_TRUE(e.allows(0.3, 21.0 * (1.0 + 1e-9)));  // a rounding error above it
  EXPECT_FALSE(e.allows(0.3, 21.01));
  EXPECT_FALSE(e.allows(0.3, -21.01));
  EXPECT_TRUE(VelocityEnvelope().allows(0.3, 1e6));  // empty: no limit
  EXPECT_FALSE(VelocityEnvelope().allows(0.3, NAN));
  EXPECT_FALSE(e.allows(NAN, 1.0));
  // The same comparison for a plain limit (the executor's stage1/max_initial_velocity).
  EXPECT_TRUE(withinVelocityLimit(21.0, 21.0));
  EXPECT_TRUE(withinVelocityLimit(-21.0, 21.0));
  EXPECT_FALSE(withinVelocityLimit(21.001, 21.0));
  EXPECT_FALSE(withinVelocityLimit(NAN, 21.0));
}

TEST(VelocityEnvelopeTable, BadTablesAreRejected) {
  EXPECT_THROW(VelocityEnvelope({}, {}, {}), std::invalid_argument);
  EXPECT_THROW(VelocityEnvelope({0.0, 0.0}, {1, 1}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(VelocityEnvelope({0.0, 1.0}, {1}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(VelocityEnvelope({0.0, 1.0}, {1, -1}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(VelocityEnvelope({0.0, NAN}, {1, 1}, {1, 1}), std::invalid_argument);
}

// ---- Against a one-joint arm ----------------------------------------------------------------------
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

TEST(VelocityEnvelopeLever, LawEq7LetsThePivotPointMoveAlongTheTool) {
  // At theta = 1 a pure rotation still gives Eq. 7 w (L cos theta + r) / r: the pivot point's
  // velocity along the tool does not turn it. Law kEq7 finds that motion; the joint binds at 2 rad/s.
  const ArmKinematics arm = ArmKinematics::fromUrdf(lever(3.0), "base", "tip");
  Stage1Setup setup = leverSetup();
  setup.stage1.law = Stage1Law::kEq7;
  for (double theta : {0.0, 1.0}) {
    const double expected = kJointSpeed * (kLever * std::cos(theta) + kRadius) / kRadius;
    for (int dir : {1, -1}) {
      const EnvelopePoint p = maxInitialVelocity(arm, setup, theta, dir, 40.0, 0.001);
      EXPECT_NEAR(p.max_velocity, expected, 0.01) << theta << " " << dir;
      EXPECT_EQ(p.binding.limit, Stage1Limit::kJointVelocity);
      EXPECT_NEAR(p.at_limit.delivered, dir * p.max_velocity, 0.01 * expected);
    }
  }
}

TEST(VelocityEnvelopeLever, GripTorqueSetsTheRampOfTheGrippedTool) {
  // About the accelerating pivot the gripped tool needs J alpha + m r a_perp: at theta = 0 a
  // rotation at w gives alpha = dw/dt and a_perp = L dw/dt, so the cosine ramp to w must last
  // (pi / 2) w (J + m r L) / torque.
  const ArmKinematics arm = ArmKinematics::fromUrdf(lever(3.0), "base", "tip");
  Stage1Setup setup = leverSetup();
  setup.stage1.joint_accelerations.clear();
  setup.stage1.max_grip_torque = 0.02;
  setup.tool_mass = 0.05;
  setup.tool_inertia = 0.0001;
  const double theta_dot0 = 8.0, w = kRadius * theta_dot0 / (kLever + kRadius);
  const double j = 0.0001 + 0.05 * kRadius * kRadius;
  EXPECT_NEAR(stage1RampTime(arm, setup, 0.0, theta_dot0), 0.5 * M_PI * w * (j + 0.05 * kRadius * kLever) / 0.02, 1e-4);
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

TEST(VelocityEnvelopeBaxter, LawEq7GivesEq7AndKeepsThePivotPlane) {
  // The joint velocities law kEq7 commands, mapped through the kinematics' own Jacobian: Eq. 7's
  // theta_dot_0, nothing along the pivot axis, no tilt; and more than the fixed twist delivers.
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxterUrdf(), "base", "left_gripper");
  Stage1Setup eq7 = baxterEq7Setup(0.084);
  for (double theta : {0.0, 0.5, 1.0}) {
    for (double v : {12.0, -12.0}) {
      double scale = 0.0;
      const Eigen::VectorXd qd = stage1JointVelocities(arm, eq7.start_pose, eq7, theta, v, 1.0, &scale);
      EXPECT_EQ(scale, 1.0);
      const Eigen::Matrix<double, 6, 1> twist = arm.jacobianAt(eq7.start_pose, eq7.tip_T_pivot) * qd;
      const Eigen::Matrix3d r = (arm.forward(eq7.start_pose) * eq7.tip_T_pivot).linear().transpose();
      const Eigen::Vector3d lin = r * twist.head<3>(), ang = r * twist.tail<3>();
      EXPECT_NEAR(angularVelocityFromGripper(lin.x(), lin.y(), ang.z(), theta, 0.084), v, 1e-3 * std::abs(v));
      EXPECT_NEAR(lin.z(), 0.0, 1e-4);
      EXPECT_NEAR(ang.x(), 0.0, 1e-3);
      EXPECT_NEAR(ang.y(), 0.0, 1e-3);
    }
    for (int dir : {1, -1}) {
      const EnvelopePoint free_law = maxInitialVelocity(arm, eq7, theta, dir);
      const EnvelopePoint fixed = maxInitialVelocity(arm, baxterSetup(0.084), theta, dir);
      EXPECT_GE(free_law.max_velocity, fixed.max_velocity) << theta << " " << dir;
      EXPECT_TRUE(checkStage1(arm, eq7, theta, dir * free_law.max_velocity).feasible);
    }
  }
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

// ---- The planner plans within it ------------------------------------------------------------------
TEST(VelocityEnvelopePlanner, ActionsBeyondTheEnvelopeAreNotInTheStatesActionSet) {
  PivotModel<double> model;
  model.friction = FrictionParameters<double>::make(0.00568, 11.976);
  MdpConfig config;
  config.velocities = {0.0, 21.0, 0.28};
  // 12 rad/s towards +theta below 0.5 rad, 6 above.
  config.envelope = VelocityEnvelope({0.0, 0.45, 0.5, 1.75}, {12.0, 12.0, 6.0, 6.0}, {12.0, 12.0, 6.0, 6.0});
  const PivotMdp mdp(config, model);
  const TransitionTable table(mdp);
  for (std::size_t s = 0; s < table.states(); ++s) {
    const double theta = mdp.states().value(s);
    for (std::size_t a = 0; a < table.actions(); ++a) {
      const double v = mdp.actions()[a].velocity;
      if (!config.envelope.allows(theta, v)) {
        EXPECT_TRUE(table.at(s, a).failed()) << theta << " " << v;
      }
    }
  }
  // Without the envelope a fast action from 0 that stays in range succeeds; with it, it fails.
  MdpConfig open = config;
  open.envelope = VelocityEnvelope();
  const PivotMdp open_mdp(open, model);
  const TransitionTable open_table(open_mdp);
  const std::size_t fast = 50 * config.finger_distances.size() + 4;  // 14 rad/s, widest grip
  ASSERT_GT(mdp.actions()[fast].velocity, 12.0);
  EXPECT_FALSE(open_table.at(0, fast).failed());
  EXPECT_TRUE(table.at(0, fast).failed());
}

TEST(VelocityEnvelopePlanner, ThePlannerAnswersWithinTheEnvelopeOrSaysItCannot) {
  PivotModel<double> model;
  model.friction = FrictionParameters<double>::make(0.00568, 11.976);
  PlannerConfig config;
  config.mdp.velocities = {0.0, 21.0, 0.28};
  config.mdp.envelope = VelocityEnvelope({0.0, 1.75}, {9.0, 9.0}, {9.0, 9.0});
  PivotPlanner planner(config, model.tool, model.friction);
  PlanRequest r;
  r.current_angle = 0.0;
  r.target_angle = 0.79;
  const PlanAnswer a = planner.plan(r);
  ASSERT_TRUE(a.success) << a.message;
  EXPECT_LE(a.initial_velocity, 9.0 + 1e-9);
  // The same goal without the envelope takes a faster single step.
  PlannerConfig open = config;
  open.mdp.envelope = VelocityEnvelope();
  PivotPlanner open_planner(open, model.tool, model.friction);
  const PlanAnswer b = open_planner.plan(r);
  ASSERT_TRUE(b.success) << b.message;
  EXPECT_GT(b.initial_velocity, 9.0);
  EXPECT_LE(b.steps_to_goal, a.steps_to_goal);
  // An envelope too small for any move from here: no action, with a reason.
  PlannerConfig tiny = config;
  tiny.mdp.envelope = VelocityEnvelope({0.0, 1.75}, {0.1, 0.1}, {0.1, 0.1});
  PivotPlanner tiny_planner(tiny, model.tool, model.friction);
  const PlanAnswer c = tiny_planner.plan(r);
  EXPECT_FALSE(c.success);
  EXPECT_NE(c.message.find("unreachable"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("velocity envelope"), std::string::npos) << c.message;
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

TEST(VelocityEnvelopeTable, AMarginScalesEveryLimitAndKeepsTheRest) {
  VelocityEnvelope e({0.0, 0.5}, {20.0, 10.0}, {22.0, 12.0});
  e.setStopDecelerations({1200.0, 1000.0}, {1300.0, 1100.0});
  e.scaleLimits(0.97);
  EXPECT_NEAR(e.limit(0.0, 1.0), 19.4, 1e-12);
  EXPECT_NEAR(e.limit(0.5, -1.0), 11.64, 1e-12);
  EXPECT_FALSE(e.allows(0.0, 20.0));
  EXPECT_DOUBLE_EQ(e.stopDeceleration(0.0, 1.0, 0.0), 1200.0);
  EXPECT_THROW(e.scaleLimits(0.0), std::invalid_argument);
  EXPECT_THROW(e.scaleLimits(1.5), std::invalid_argument);
}

TEST(VelocityEnvelopeTable, TheStopOfAnActionIsTheTablesWhenAskedAndItHasOne) {
  VelocityEnvelope e({0.0, 0.5}, {20.0, 10.0}, {22.0, 12.0});
  e.setStopDecelerations({1200.0, 1000.0}, {1300.0, 1100.0});
  const StopProfile configured = StopProfile::finite(900.0);
  EXPECT_DOUBLE_EQ(stopFor(e, false, configured, 0.5, 5.0).deceleration, 900.0);
  EXPECT_DOUBLE_EQ(stopFor(e, true, configured, 0.5, 5.0).deceleration, 1000.0);
  EXPECT_DOUBLE_EQ(stopFor(e, true, configured, 0.5, -5.0).deceleration, 1100.0);
  EXPECT_DOUBLE_EQ(stopFor(VelocityEnvelope({0.0}, {1.0}, {1.0}), true, configured, 0.0, 1.0).deceleration, 900.0);
  EXPECT_TRUE(stopFor(e, false, StopProfile::instantaneous(), 0.0, 1.0).isInstantaneous());
}

TEST(VelocityEnvelopeTable, TheStopOfAnActionCarriesTheTablesSplit) {
  VelocityEnvelope e({0.0, 0.5}, {20.0, 10.0}, {22.0, 12.0});
  e.setStopDecelerations({1200.0, 1000.0}, {1300.0, 1100.0});
  e.setStopShares({0.2, 0.25}, {0.3, 0.35}, {0.1, 0.4}, {0.8, 1.1});
  const StopProfile s = stopFor(e, true, StopProfile::finite(900.0), 0.5, -5.0);
  EXPECT_DOUBLE_EQ(s.turn_share, 0.35);
  EXPECT_DOUBLE_EQ(s.along_share, 1.1);
  EXPECT_DOUBLE_EQ(stopFor(e, true, StopProfile::finite(900.0), 0.0, 5.0).along_share, 0.1);
  // Not from the envelope, or dropped (release/stop_split false): the configured stop, all across.
  EXPECT_DOUBLE_EQ(stopFor(e, false, StopProfile::finite(900.0), 0.5, -5.0).along_share, 0.0);
  e.clearStopShares();
  EXPECT_FALSE(e.hasStopShares());
  EXPECT_DOUBLE_EQ(stopFor(e, true, StopProfile::finite(900.0), 0.5, -5.0).along_share, 0.0);
  EXPECT_DOUBLE_EQ(stopFor(e, true, StopProfile::finite(900.0), 0.5, -5.0).deceleration, 1100.0);
  EXPECT_THROW(e.setStopShares({0.2}, {0.3, 0.35}, {0.1, 0.4}, {0.8, 1.1}), std::invalid_argument);
  EXPECT_THROW(e.setStopShares({0.2, NAN}, {0.3, 0.35}, {0.1, 0.4}, {0.8, 1.1}), std::invalid_argument);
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

TEST(VelocityEnvelopeTable, TheStopOfAnActionCarriesTheRampWhereAGripIsConfigured) {
  VelocityEnvelope e({0.0, 0.5}, {20.0, 10.0}, {22.0, 12.0});
  e.setStopDecelerations({1200.0, 1000.0}, {1300.0, 1100.0});
  e.setRampAccelerations({80.0, 75.0}, {70.0, 65.0});
  const StopProfile gripped = StopProfile::finite(900.0).withRamp(0.0, 0.016);
  EXPECT_DOUBLE_EQ(stopFor(e, true, gripped, 0.5, -5.0).ramp_acceleration, 65.0);
  EXPECT_DOUBLE_EQ(stopFor(e, true, gripped, 0.0, 5.0).ramp_acceleration, 80.0);
  EXPECT_DOUBLE_EQ(stopFor(e, true, gripped, 0.0, 5.0).grip_distance, 0.016);
  // No grip configured (release/ramp_slip false, or no executor): no ramp; not from the envelope:
  // the configured one.
  EXPECT_DOUBLE_EQ(stopFor(e, true, StopProfile::finite(900.0), 0.5, -5.0).ramp_acceleration, 0.0);
  EXPECT_DOUBLE_EQ(stopFor(e, false, gripped, 0.5, -5.0).ramp_acceleration, 0.0);
  EXPECT_THROW(e.setRampAccelerations({80.0}, {70.0, 65.0}), std::invalid_argument);
  EXPECT_THROW(e.setRampAccelerations({80.0, -1.0}, {70.0, 65.0}), std::invalid_argument);
  EXPECT_THROW(e.setRampAccelerations({80.0, INFINITY}, {70.0, 65.0}), std::invalid_argument);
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
