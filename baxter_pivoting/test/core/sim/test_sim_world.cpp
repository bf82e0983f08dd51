// SimWorld: the robot's enable/stop state, stepping arms, grippers and tool together (the tool
// feels the pivot's motion and the fingers of the moment), gripping only where the tool is, and the
// efforts and endpoint wrench from the arm model.
#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/sim/sim_world.h"
#include "baxter_pivoting/testing/baxter_arm.h"

using namespace baxter_pivoting;

constexpr double kInf = std::numeric_limits<double>::infinity();

namespace {


// sim.yaml's start pose: approach axis along base x, pivot axis vertical.
Eigen::VectorXd startPose(const std::string& side) {
  Eigen::VectorXd q(7);
  const double s = side == "left" ? 1.0 : -1.0;
  q << 0.8955 * s, 0.6469, -0.9990 * s, 2.1906, 0.8369 * s, -0.7067, -0.0022 * s;
  return q;
}

// launch/pivot_frames.launch's pivot: 15 mm behind the tip, z along the closing axis.
Eigen::Isometry3d gripperTPivot() { return baxter_pivoting::testing::baxterTipToPivot(); }

SimLimb makeLimb(const std::string& side, double gripper_start, bool dynamics = true) {
  const std::string& urdf = baxter_pivoting::testing::baxterUrdf();
  SimLimb limb;
  limb.side = side;
  limb.kinematics = std::make_unique<ArmKinematics>(ArmKinematics::fromUrdf(urdf, "base", side + "_gripper"));
  if (dynamics) limb.dynamics = std::make_unique<ArmDynamics>(ArmDynamics::fromUrdf(urdf, "base", side + "_gripper"));
  SimArmConfig arm;
  arm.names = limb.kinematics->jointNames();
  arm.limits = limb.kinematics->limits();
  arm.max_acceleration = {10, 10, 10, 10, 20, 20, 20};  // sim.yaml's
  limb.arm = std::make_unique<SimArm>(arm, startPose(side));
  SimGripperConfig g;
  g.finger_sigma = 0.0;
  g.start_calibrated = true;
  g.start_position = gripper_start;
  limb.gripper = std::make_unique<SimGripper>(g);
  return limb;
}

// Both arms, the tool in the left gripper; the fingers at `left_gripper` % (0: squeezing the tool,
// 10: 20.2 mm, just wider than the tool's 18.9 mm).
SimWorld makeWorld(double left_gripper, bool enabled = true, bool dynamics = true) {
  std::vector<SimLimb> limbs;
  limbs.push_back(makeLimb("left", left_gripper, dynamics));
  limbs.push_back(makeLimb("right", 0.0, dynamics));
  auto tool = std::make_unique<SimTool>(ToolParameters{}, FrictionParameters<double>::make(0.00568, 11.976),
                                        InertialCoupling::kEq7, 0.0);
  return SimWorld(std::move(limbs), 0, std::move(tool), gripperTPivot(), enabled);
}

// Turns the left arm's s0 (vertical, so the pivot swings sideways in the tool's plane) at `speed`
// for `seconds`, then stops it as fast as the joint can, and lets everything settle; 1 kHz steps.
double swingAndStop(SimWorld& w, double speed, double seconds) {
  const double dt = 1e-3;
  double t = 0.0;
  const auto& names = w.limb(0).arm->config().names;
  for (; t < seconds; t += dt) {
    w.limb(0).arm->command(kVelocityMode, {names[0]}, {speed}, t);
    w.step(dt, t);
  }
  w.limb(0).arm->command(kVelocityMode, {names[0]}, {0.0}, t);
  for (const double end = t + 0.5; t < end; t += dt) {
    w.limb(0).arm->command(kVelocityMode, {names[0]}, {0.0}, t);
    w.step(dt, t);
  }
  return t;
}

}  // namespace

TEST(SimWorld, EnableStopReset) {
  SimWorld w = makeWorld(0.0, false);
  EXPECT_FALSE(w.enabled());
  EXPECT_TRUE(w.setEnabled(true));
  EXPECT_TRUE(w.enabled());
  w.stop();
  EXPECT_TRUE(w.stopped());
  EXPECT_FALSE(w.enabled());
  EXPECT_FALSE(w.setEnabled(true)) << "a stopped robot must be reset before enabling";
  EXPECT_FALSE(w.enabled());
  w.reset();
  EXPECT_FALSE(w.stopped());
  EXPECT_FALSE(w.enabled()) << "reset leaves the robot disabled";
  EXPECT_TRUE(w.setEnabled(true));
  EXPECT_TRUE(w.enabled());
}

TEST(SimWorld, DisabledNothingMoves) {
  SimWorld w = makeWorld(10.0, false);
  const Eigen::VectorXd q0 = w.limb(0).arm->q();
  ASSERT_EQ(w.limb(0).gripper->handle(65538, "go", "{\"position\": 50}", 0.0).status, GripperCommandStatus::kAccepted);
  swingAndStop(w, 0.3, 0.2);
  EXPECT_LT((w.limb(0).arm->q() - q0).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(w.limb(0).gripper->position(), 10.0);
  // The loose tool feels only the sliver of gravity in its (almost horizontal) plane, not the
  // commanded swing (which turns it by > 0.05 rad when enabled, below).
  EXPECT_NEAR(w.tool().theta(), 0.0, 1e-4);
}

TEST(SimWorld, AnAbruptStopTurnsTheLooselyHeldToolOnly) {
  // Loose fingers: the stop hands the pivot's motion to the tool, which turns on.
  SimWorld loose = makeWorld(10.0);
  swingAndStop(loose, 0.3, 0.3);
  EXPECT_GT(std::abs(loose.tool().theta()), 0.05) << "the tool did not feel the stop";
  // Squeezed: the same motion leaves the tool where it is in the gripper.
  SimWorld held = makeWorld(0.0);
  swingAndStop(held, 0.3, 0.3);
  EXPECT_LT(std::abs(held.tool().theta()), 1e-3);
  // The arm itself moved the same in both.
  EXPECT_NEAR(loose.limb(0).arm->q()[0], held.limb(0).arm->q()[0], 1e-9);
  EXPECT_GT(std::abs(loose.limb(0).arm->q()[0] - startPose("left")[0]), 0.05);
}

TEST(SimWorld, OnlyTheToolsGripperGrips) {
  SimWorld w = makeWorld(0.0);
  w.step(1e-3, 0.0);
  EXPECT_TRUE(w.gripping(0));
  EXPECT_FALSE(w.gripping(1)) << "the right gripper is closed on nothing";
  SimWorld open = makeWorld(10.0);
  open.step(1e-3, 0.0);
  EXPECT_FALSE(open.gripping(0));
}

TEST(SimWorld, PivotFollowsTheArm) {
  SimWorld w = makeWorld(0.0);
  const Eigen::Isometry3d expected = w.limb(0).kinematics->forward(w.limb(0).arm->q()) * gripperTPivot();
  EXPECT_LT((w.basePivot().matrix() - expected.matrix()).norm(), 1e-12);
  // sim.yaml's start pose puts the pivot axis vertical.
  EXPECT_GT(std::abs(w.basePivot().linear().col(2).z()), 0.99);
}

TEST(SimWorld, EffortsHoldTheArmAndTheTool) {
  SimWorld w = makeWorld(0.0);
  w.step(1e-3, 0.0);
  const SimLimb& left = w.limb(0);
  const Eigen::Vector3d g(0, 0, -9.81);
  // At rest: the arm's gravity torques plus the tool's weight through the Jacobian.
  const Eigen::Matrix<double, 6, 1> wrench = w.endpointWrench(0);
  EXPECT_NEAR(wrench[2], -0.024 * 9.81, 1e-9) << "the held tool's weight";
  const Eigen::VectorXd expected =
      left.dynamics->gravityTorques(left.arm->q(), g) - left.kinematics->jacobian(left.arm->q()).transpose() * wrench;
  EXPECT_LT((w.jointEfforts(0) - expected).norm(), 1e-9);
  EXPECT_GT(w.jointEfforts(0).norm(), 1.0);
  // The right gripper holds nothing.
  EXPECT_DOUBLE_EQ(w.endpointWrench(1).norm(), 0.0);
  // Without a dynamics model, zeros.
  SimWorld bare = makeWorld(0.0, true, false);
  EXPECT_DOUBLE_EQ(bare.jointEfforts(0).norm(), 0.0);
  EXPECT_DOUBLE_EQ(bare.endpointWrench(0).norm(), 0.0);
}

TEST(SimWorld, EffortsIncludeTheMotionsInertia) {
  SimWorld w = makeWorld(0.0);
  const auto& names = w.limb(0).arm->config().names;
  double t = 0.0;
  for (; t < 0.002; t += 1e-3) {
    w.limb(0).arm->command(kVelocityMode, {names[1]}, {1.0}, t);
    w.step(1e-3, t);
  }
  const SimLimb& left = w.limb(0);
  ASSERT_NEAR(std::abs(left.arm->qdd()[1]), 10.0, 1e-6) << "s1 accelerates at its limit";
  const Eigen::VectorXd at_rest = left.dynamics->gravityTorques(left.arm->q(), Eigen::Vector3d(0, 0, -9.81)) -
                                  left.kinematics->jacobian(left.arm->q()).transpose() * w.endpointWrench(0);
  // 10 rad/s^2 about s1 moves the whole arm: over 1 kg m^2 of inertia about that axis.
  EXPECT_GT(std::abs(w.jointEfforts(0)[1] - at_rest[1]), 10.0);
}

TEST(SimWorld, TorqueModeRunsOnEachLimbsDynamics) {
  // The world hands each arm its limb's ArmDynamics and gravity: zero torque holds still under the
  // gravity compensation, and a w2 torque's first step is (M + dt b)^-1 tau.
  SimWorld w = makeWorld(0.0);
  ASSERT_TRUE(w.limb(0).arm->hasDynamics());
  ASSERT_TRUE(w.limb(1).arm->hasDynamics());
  const auto& names = w.limb(1).arm->config().names;
  const Eigen::VectorXd q0 = w.limb(1).arm->q();
  double t = 0.0;
  for (; t < 0.1; t += 1e-3) {
    ASSERT_EQ(w.limb(1).arm->command(kTorqueMode, names, std::vector<double>(7, 0.0), t), "");
    w.step(1e-3, t + 1e-3);
  }
  EXPECT_EQ(w.limb(1).arm->mode(), kTorqueMode);
  EXPECT_LT((w.limb(1).arm->q() - q0).cwiseAbs().maxCoeff(), 1e-12);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(7);
  tau[6] = 0.2;
  Eigen::MatrixXd a = w.limb(1).dynamics->massMatrix(q0);
  a.diagonal().array() += 1e-3 * w.limb(1).arm->config().joint_damping;
  const Eigen::VectorXd expected = a.ldlt().solve(tau);
  ASSERT_EQ(w.limb(1).arm->command(kTorqueMode, {names[6]}, {0.2}, t), "");
  w.step(1e-3, t + 1e-3);
  EXPECT_LT((w.limb(1).arm->qdd() - expected).norm(), 1e-9 * expected.norm());
  // Disabled: nothing moves, torque mode ends.
  w.setEnabled(false);
  const Eigen::VectorXd q1 = w.limb(1).arm->q();
  ASSERT_EQ(w.limb(1).arm->command(kTorqueMode, {names[6]}, {0.2}, t + 0.002), "");
  w.step(1e-3, t + 0.003);
  EXPECT_DOUBLE_EQ((w.limb(1).arm->q() - q1).norm(), 0.0);
  EXPECT_EQ(w.limb(1).arm->mode(), kPositionMode);
  // Without a dynamics model the limb refuses TORQUE_MODE, saying why.
  SimWorld bare = makeWorld(0.0, true, false);
  EXPECT_FALSE(bare.limb(0).arm->hasDynamics());
  const std::string left_w2 = bare.limb(0).arm->config().names[6];
  EXPECT_NE(bare.limb(0).arm->command(kTorqueMode, {left_w2}, {0.2}, 0.0).find("dynamics"), std::string::npos);
}

TEST(SimWorld, BadAssemblyThrows) {
  auto tool = [] {
    return std::make_unique<SimTool>(ToolParameters{}, FrictionParameters<double>::make(0.00568, 11.976),
                                     InertialCoupling::kEq7, 0.0);
  };
  EXPECT_THROW(SimWorld({}, 0, tool(), gripperTPivot(), true), std::invalid_argument);
  {
    std::vector<SimLimb> limbs;
    limbs.push_back(makeLimb("left", 0.0));
    EXPECT_THROW(SimWorld(std::move(limbs), 1, tool(), gripperTPivot(), true), std::invalid_argument);
  }
  {
    std::vector<SimLimb> limbs;
    limbs.push_back(makeLimb("left", 0.0));
    EXPECT_THROW(SimWorld(std::move(limbs), 0, nullptr, gripperTPivot(), true), std::invalid_argument);
  }
  {
    std::vector<SimLimb> limbs;
    limbs.push_back(makeLimb("left", 0.0));
    limbs[0].gripper.reset();
    EXPECT_THROW(SimWorld(std::move(limbs), 0, tool(), gripperTPivot(), true), std::invalid_argument);
  }
}

TEST(SimWorld, RegraspMovesTheGripAlongTheToolAndKeepsItsAngle) {
  SimWorld w = makeWorld(0.0);
  w.setToolAngle(0.4);
  w.step(1e-3, 0.0);
  const ToolParameters before = w.tool().model().tool;
  const Eigen::Vector3d torque_before = w.endpointWrench(0).tail<3>();
  const RegraspResult r = w.regrasp(0.01);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.radius, before.radius + 0.01, 1e-12);
  EXPECT_NE(r.message.find("0.084"), std::string::npos) << r.message;
  // The camera's tag (r + tag_offset from the pivot) follows r; the angle stays.
  EXPECT_NEAR(w.snapshotTool().radius, before.radius + 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(w.snapshotTool().theta, 0.4);
  EXPECT_DOUBLE_EQ(w.snapshotTool().omega, 0.0);
  // Everything that depends on r follows: J = I + m r^2, the coupling, the weight's lever.
  const double r1 = before.radius + 0.01;
  EXPECT_NEAR(w.tool().model().tool.pivotInertia(), before.inertia + before.mass * r1 * r1, 1e-15);
  EXPECT_NEAR(w.tool().coupling(), w.tool().model().tool.pivotInertia() / r1, 1e-12);  // eq7: c = J / r
  const double lever = (w.endpointWrench(0).tail<3>() - torque_before).norm();
  EXPECT_NEAR(lever, before.mass * 9.81 * 0.01, 2e-5) << "the weight now acts 10 mm further out";
  // Still in the grip: it stays put through a second of holding.
  for (double t = 1e-3; t < 1.0; t += 1e-3) w.step(1e-3, t);
  EXPECT_TRUE(w.gripping(0));
  EXPECT_NEAR(w.tool().theta(), 0.4, 1e-9);
  // Back by the same shift: the paper's r again.
  ASSERT_TRUE(w.regrasp(-0.01).success);
  EXPECT_NEAR(w.snapshotTool().radius, before.radius, 1e-12);
}

TEST(SimWorld, RegraspRefusesBadShiftsAndATurningTool) {
  SimWorld w = makeWorld(0.0);
  w.step(1e-3, 0.0);
  const double r0 = w.snapshotTool().radius;
  for (double shift : {std::nan(""), kInf, -kInf, -r0, -0.1}) {
    const RegraspResult r = w.regrasp(shift);
    EXPECT_FALSE(r.success) << shift;
    EXPECT_FALSE(r.message.empty());
    EXPECT_DOUBLE_EQ(r.radius, r0) << shift;
    EXPECT_DOUBLE_EQ(w.snapshotTool().radius, r0) << shift;
  }
  EXPECT_NE(w.regrasp(NAN).message.find("finite"), std::string::npos);
  EXPECT_NE(w.regrasp(-0.1).message.find("r > 0"), std::string::npos);
  // Loose fingers and a stop: the tool turns on in the fingers, and is not re-gripped meanwhile.
  SimWorld loose = makeWorld(10.0);
  const auto& names = loose.limb(0).arm->config().names;
  double t = 0.0;
  for (; t < 0.3; t += 1e-3) {
    loose.limb(0).arm->command(kVelocityMode, {names[0]}, {0.3}, t);
    loose.step(1e-3, t);
  }
  for (const double end = t + 0.05; t < end; t += 1e-3) {
    loose.limb(0).arm->command(kVelocityMode, {names[0]}, {0.0}, t);
    loose.step(1e-3, t);
  }
  ASSERT_GT(std::abs(loose.snapshotTool().omega), 0.01) << "the tool should still turn";
  const RegraspResult turning = loose.regrasp(0.01);
  EXPECT_FALSE(turning.success);
  EXPECT_NE(turning.message.find("turning"), std::string::npos) << turning.message;
  EXPECT_DOUBLE_EQ(loose.snapshotTool().radius, r0);
}

TEST(SimWorld, PadForceOnlyInTheToolsGripper) {
  SimWorld w = makeWorld(0.0);
  w.step(1e-3, 0.0);
  // The default pads (10 kN/m) squeezed from 18.9 to 16 mm.
  EXPECT_NEAR(w.padForce(0), 29.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.padForce(1), 0.0) << "the right gripper is closed on nothing";
  SimWorld open = makeWorld(10.0);
  open.step(1e-3, 0.0);
  EXPECT_DOUBLE_EQ(open.padForce(0), 0.0);
}
