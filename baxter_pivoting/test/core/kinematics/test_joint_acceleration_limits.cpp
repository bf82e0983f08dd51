// Joint-space inertia, gravity torques and acceleration budgets: a one-joint pendulum with known
// numbers, the URDF's inertials gathered per joint, and Baxter's chain against finite differences of
// its kinetic and potential energy computed from body positions alone.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/kinematics/joint_acceleration_limits.h"
#include "baxter_pivoting/testing/baxter_arm.h"

using namespace baxter_pivoting;

namespace {

using baxter_pivoting::testing::baxterUrdf;

// A pendulum: one revolute joint about base y, a 2 kg body 0.5 m along the link's x (its own
// inertia 0.01 about every axis), a fixed child with 1 kg more at 0.2 m, and a prismatic "finger"
// (0.5 kg) hanging off the tip outside the chain.
const char* kPendulum = R"(<?xml version="1.0"?>
<robot name="pendulum">
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="weight"><inertial><origin xyz="0 0 0"/><mass value="1"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="tip"/>
  <link name="finger"><inertial><origin xyz="0 0 0"/><mass value="0.5"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" velocity="2" effort="30"/></joint>
  <joint name="w" type="fixed"><parent link="arm"/><child link="weight"/><origin xyz="0.2 0 0"/></joint>
  <joint name="t" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="1 0 0"/></joint>
  <joint name="f" type="prismatic"><parent link="tip"/><child link="finger"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.01" velocity="1" effort="5"/></joint>
</robot>)";

constexpr double kG = 9.81;

}  // namespace

TEST(RigidBodyInertia, CombinedUsesTheParallelAxisTheorem) {
  RigidBodyInertia a, b;
  a.mass = 1.0;
  a.com = Eigen::Vector3d(1, 0, 0);
  b.mass = 3.0;
  b.com = Eigen::Vector3d(-1, 0, 0);
  b.inertia = 0.1 * Eigen::Matrix3d::Identity();
  const RigidBodyInertia c = a.combined(b);
  EXPECT_DOUBLE_EQ(c.mass, 4.0);
  EXPECT_NEAR((c.com - Eigen::Vector3d(-0.5, 0, 0)).norm(), 0.0, 1e-12);
  // About z through the common com: 1 (1.5)^2 + 3 (0.5)^2 + 0.1; about x only b's own 0.1.
  EXPECT_NEAR(c.inertia(2, 2), 2.25 + 0.75 + 0.1, 1e-12);
  EXPECT_NEAR(c.inertia(0, 0), 0.1, 1e-12);
  // About the line x = 2 (parallel to z): the same as summing each body's own.
  EXPECT_NEAR(c.inertiaAbout({2, 0, 0}, {0, 0, 1}), 1.0 * 1.0 + 3.0 * 9.0 + 0.1, 1e-12);
}

TEST(JointAccelerationLimits, PendulumInertiaAndGravityMatchTheFormulae) {
  const ArmKinematics arm = ArmKinematics::fromUrdf(kPendulum, "base", "tip");
  ASSERT_EQ(arm.dof(), 1);
  EXPECT_DOUBLE_EQ(arm.efforts()[0], 30.0);
  // The fixed weight and the finger below the tip move with the one joint.
  ASSERT_EQ(arm.segmentInertias().size(), 1u);
  EXPECT_NEAR(arm.segmentInertias()[0].mass, 3.5, 1e-12);

  RigidBodyInertia none;
  // Point masses at 0.5 (2 kg, + 0.01 own), 0.2 (1 kg) and 1.0 (0.5 kg) from the axis.
  const double inertia = 2.0 * 0.25 + 0.01 + 1.0 * 0.04 + 0.5 * 1.0;
  for (double q : {0.0, 0.7, -1.2}) {
    const Eigen::VectorXd qv = Eigen::VectorXd::Constant(1, q);
    EXPECT_NEAR(jointSpaceInertia(arm, qv, none)(0, 0), inertia, 1e-12) << q;
    // Rotating about +y by q lifts x towards -z: the holding torque is -(sum m x) g cos q about +y.
    const double moment = 2.0 * 0.5 + 1.0 * 0.2 + 0.5 * 1.0;
    EXPECT_NEAR(gravityTorques(arm, qv, {0, 0, -kG}, none)[0], -moment * kG * std::cos(q), 1e-9) << q;
  }
  // A payload at the tip adds m L^2 plus its own inertia about the axis.
  RigidBodyInertia tool;
  tool.mass = 0.1;
  tool.com = Eigen::Vector3d(0.1, 0, 0);  // 1.1 m from the axis
  tool.inertia = 0.002 * Eigen::Matrix3d::Identity();
  EXPECT_NEAR(jointSpaceInertia(arm, Eigen::VectorXd::Zero(1), tool)(0, 0), inertia + 0.1 * 1.21 + 0.002, 1e-12);

  // The budget: (effort - |gravity|) / inertia; horizontal, gravity eats part of the 30 N m.
  const auto b = jointAccelerationLimits(arm, Eigen::VectorXd::Zero(1), {0, 0, -kG}, none);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].acceleration, (30.0 - 1.7 * kG) / inertia, 1e-9);
  // Hanging straight down (q = pi/2 turns x to -z): no gravity torque, the whole effort accelerates.
  const auto hanging = jointAccelerationLimits(arm, Eigen::VectorXd::Constant(1, M_PI / 2), {0, 0, -kG}, none);
  EXPECT_NEAR(hanging[0].acceleration, 30.0 / inertia, 1e-9);
}

TEST(JointAccelerationLimits, GravityTooStrongForTheEffortGivesZeroNotNegative) {
  const ArmKinematics arm = ArmKinematics::fromUrdf(kPendulum, "base", "tip");
  const auto b = jointAccelerationLimits(arm, Eigen::VectorXd::Zero(1), {0, 0, -30.0}, RigidBodyInertia{});
  EXPECT_EQ(b[0].acceleration, 0.0);
}

TEST(JointAccelerationLimits, BaxterInertiaMatchesKineticEnergyFromBodyPositions) {
  ASSERT_FALSE(baxterUrdf().empty());
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxterUrdf(), "base", "left_gripper");
  Eigen::VectorXd q(7);
  q << 0.7138, 0.5059, -1.4892, 1.7169, 0.5119, 0.5462, 0.0;
  const RigidBodyInertia none;
  const Eigen::MatrixXd m = jointSpaceInertia(arm, q, none);
  EXPECT_NEAR((m - m.transpose()).norm(), 0.0, 1e-12);
  EXPECT_GT(m.ldlt().vectorD().minCoeff(), 0.0);  // positive definite

  // Kinetic energy of a joint velocity qd from each body's com velocity and rotation rate, both by
  // central differences of the moving frames (no Jacobian involved): 0.5 qd^T M qd.
  const Eigen::VectorXd qd = (Eigen::VectorXd(7) << 0.3, -0.2, 0.5, 0.1, -0.7, 0.9, 0.4).finished();
  const double h = 1e-6;
  const auto before = arm.movingFrames(q - h * qd), after = arm.movingFrames(q + h * qd), now = arm.movingFrames(q);
  double energy = 0.0;
  for (int i = 0; i < 7; ++i) {
    const RigidBodyInertia& b = arm.segmentInertias()[static_cast<std::size_t>(i)];
    const Eigen::Vector3d v = (after[i] * b.com - before[i] * b.com) / (2 * h);
    const Eigen::AngleAxisd turn(after[i].linear() * before[i].linear().transpose());
    const Eigen::Vector3d w = turn.axis() * turn.angle() / (2 * h);
    const Eigen::Matrix3d inertia_base = now[i].linear() * b.inertia * now[i].linear().transpose();
    energy += 0.5 * b.mass * v.squaredNorm() + 0.5 * w.dot(inertia_base * w);
  }
  EXPECT_NEAR(0.5 * qd.dot(m * qd), energy, 1e-6 * energy);

  // Gravity torques are the gradient of the potential energy sum m g z_com.
  const Eigen::VectorXd tau = gravityTorques(arm, q, {0, 0, -kG}, none);
  for (int j = 0; j < 7; ++j) {
    auto potential = [&](double dq) {
      Eigen::VectorXd qq = q;
      qq[j] += dq;
      const auto frames = arm.movingFrames(qq);
      double e = 0.0;
      for (int i = 0; i < 7; ++i) {
        const RigidBodyInertia& b = arm.segmentInertias()[static_cast<std::size_t>(i)];
        e += b.mass * kG * (frames[i] * b.com).z();
      }
      return e;
    };
    EXPECT_NEAR(tau[j], (potential(1e-6) - potential(-1e-6)) / 2e-6, 1e-5) << arm.jointNames()[j];
  }
}

TEST(JointAccelerationLimits, BaxterWristBudgetComesFromTheGripperAndTool) {
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxterUrdf(), "base", "left_gripper");
  // Every joint moves something with an <inertial>; the URDF's wrist efforts are 15 N m.
  for (const RigidBodyInertia& b : arm.segmentInertias()) EXPECT_GT(b.mass, 0.0);
  EXPECT_DOUBLE_EQ(arm.efforts()[5], 15.0);
  Eigen::VectorXd q(7);
  q << 0.7138, 0.5059, -1.4892, 1.7169, 0.5119, 0.5462, 0.0;
  Eigen::Isometry3d tip_T_pivot = Eigen::Isometry3d::Identity();
  tip_T_pivot.translation() = Eigen::Vector3d(0, 0, -0.015);
  tip_T_pivot.linear() = Eigen::Quaterniond(0.5, -0.5, -0.5, -0.5).toRotationMatrix();
  const RigidBodyInertia tool = toolPayload(tip_T_pivot, 0.0, 0.05, 0.12, 0.00015);
  const auto without = jointAccelerationLimits(arm, q, {0, 0, -kG}, RigidBodyInertia{});
  const auto with = jointAccelerationLimits(arm, q, {0, 0, -kG}, tool);
  // M_ii of w1 = what lies beyond w1 about its axis, computed here from the bodies directly.
  const auto frames = arm.movingFrames(q);
  const Eigen::Vector3d axis = frames[5].linear() * arm.jointAxis(5), point = frames[5].translation();
  double beyond = tool.transformed(arm.forward(q)).inertiaAbout(point, axis);
  for (int i = 5; i < 7; ++i) beyond += arm.segmentInertias()[i].transformed(frames[i]).inertiaAbout(point, axis);
  EXPECT_NEAR(with[5].inertia, beyond, 1e-9);
  // The tool makes every joint slower, never faster; the wrist (15 N m over a few hundredths of
  // kg m^2) is far quicker than the shoulder (50 N m over the whole arm).
  for (int i = 0; i < 7; ++i) EXPECT_LE(with[i].acceleration, without[i].acceleration + 1e-9) << with[i].joint;
  EXPECT_GT(with[5].acceleration, 5.0 * with[0].acceleration);
  // Far below the demo's 400-800 rad/s^2 the issue questions, above the sim's old 20.
  EXPECT_LT(with[5].acceleration, 400.0);
  EXPECT_GT(with[5].acceleration, 20.0);
}

TEST(JointAccelerationLimits, BadInputThrows) {
  const ArmKinematics arm = ArmKinematics::fromUrdf(kPendulum, "base", "tip");
  EXPECT_THROW(gravityTorques(arm, Eigen::VectorXd::Zero(1), {0, 0, NAN}, RigidBodyInertia{}), std::invalid_argument);
  EXPECT_THROW(jointSpaceInertia(arm, Eigen::VectorXd::Zero(2), RigidBodyInertia{}), std::invalid_argument);
  EXPECT_THROW(toolPayload(Eigen::Isometry3d::Identity(), 0.0, -1.0, 0.1, 0.0), std::invalid_argument);
  // A joint without an effort limit has no budget.
  std::string no_effort = kPendulum;
  no_effort.replace(no_effort.find("effort=\"30\""), 11, "effort=\"0\"");
  const ArmKinematics free_arm = ArmKinematics::fromUrdf(no_effort, "base", "tip");
  EXPECT_THROW(jointAccelerationLimits(free_arm, Eigen::VectorXd::Zero(1), {0, 0, -kG}, RigidBodyInertia{}),
               std::invalid_argument);
}
