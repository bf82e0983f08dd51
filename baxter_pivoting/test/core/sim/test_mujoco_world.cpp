// MujocoWorld: the arms hold their pose against gravity, the tool stays in closed fingers, and
// pivoting emerges from the pads' friction: after a swing and a stop with the fingers opened to d,
// the tool turns, more when d is wider; deterministic. No friction coefficient of Eq. 4 is an
// input here: only the contact's (world/mujoco in config/sim.yaml).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include <type_traits>

#include "baxter_pivoting/sim/mujoco_world.h"
#include "baxter_pivoting/sim/sim_world.h"
#include "baxter_pivoting/testing/baxter_arm.h"

using namespace baxter_pivoting;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The analytic world stays movable behind the interface (returned by value from test helpers);
// the MuJoCo world, which owns MuJoCo's buffers, is neither copied nor moved.
static_assert(std::is_move_constructible<SimWorld>::value && std::is_move_assignable<SimWorld>::value, "");
static_assert(!std::is_copy_constructible<MujocoWorld>::value && !std::is_move_constructible<MujocoWorld>::value, "");

namespace {

constexpr double kClosed = 0.016;             // m at 0 % (sim.yaml world/gripper/closed_distance)
constexpr double kMetresPerPercent = 0.0004167;

// sim.yaml's start pose: approach axis along base x, pivot axis vertical (s0 swings the tool in its plane).
Eigen::VectorXd startPose(const std::string& side) {
  Eigen::VectorXd q(7);
  const double s = side == "left" ? 1.0 : -1.0;
  q << 0.8955 * s, 0.6469, -0.9990 * s, 2.1906, 0.8369 * s, -0.7067, -0.0022 * s;
  return q;
}

SimLimb makeLimb(const std::string& side) {
  const std::string& urdf = baxter_pivoting::testing::baxterUrdf();
  SimLimb limb;
  limb.side = side;
  limb.kinematics = std::make_unique<ArmKinematics>(ArmKinematics::fromUrdf(urdf, "base", side + "_gripper"));
  limb.dynamics = std::make_unique<ArmDynamics>(ArmDynamics::fromUrdf(urdf, "base", side + "_gripper"));
  SimArmConfig arm;
  arm.names = limb.kinematics->jointNames();
  arm.limits = limb.kinematics->limits();
  arm.max_acceleration = {20.0, 60.0, 30.0, 50.0, 450.0, 245.0, 450.0};  // sim.yaml's
  limb.arm = std::make_unique<SimArm>(arm, startPose(side));
  SimGripperConfig g;
  g.finger_sigma = 0.0;
  g.start_calibrated = true;
  g.start_position = 0.0;
  g.object_width = 0.0189;
  limb.gripper = std::make_unique<SimGripper>(g);
  return limb;
}

std::unique_ptr<MujocoWorld> makeWorld(const MujocoWorldConfig& config = {}) {
  std::vector<SimLimb> limbs;
  limbs.push_back(makeLimb("left"));
  limbs.push_back(makeLimb("right"));
  return std::make_unique<MujocoWorld>(config, std::move(limbs), 0, baxter_pivoting::testing::baxterUrdf(), "base",
                                       baxter_pivoting::testing::baxterTipToPivot(), ToolParameters{}, 0.0, true);
}

void run(MujocoWorld& w, double& t, double seconds) {
  for (const double end = t + seconds - 1e-9; t < end; t += 1e-3) w.step(1e-3, t);
}

// Holds 0.3 s; swings s0 at `speed` for 0.4 s, opening the fingers to `d` after 0.2 s; stops as
// fast as the joint can and lets the tool come to rest (0.6 s). Returns how far the tool turned.
double swingOpenStop(MujocoWorld& w, double d, double speed = 1.0) {
  double t = 0.0;
  run(w, t, 0.3);
  const double theta0 = w.snapshotTool().theta;
  const auto& names = w.limb(0).arm->config().names;
  const std::string percent = std::to_string((d - kClosed) / kMetresPerPercent);
  for (int i = 0; i < 400; ++i, t += 1e-3) {
    if (i == 200) w.limb(0).gripper->handle(65538, "go", "{\"position\": " + percent + "}", t);
    w.limb(0).arm->command(kVelocityMode, {names[0]}, {speed}, t);
    w.step(1e-3, t);
  }
  for (int i = 0; i < 600; ++i, t += 1e-3) {
    w.limb(0).arm->command(kVelocityMode, {names[0]}, {0.0}, t);
    w.step(1e-3, t);
  }
  EXPECT_LT(std::abs(w.snapshotTool().omega), 0.05) << "the tool is still turning at d " << d;
  return w.snapshotTool().theta - theta0;
}

}  // namespace

TEST(MujocoWorld, ArmsHoldTheirPoseAgainstGravity) {
  auto w = makeWorld();
  double t = 0.0;
  run(*w, t, 0.5);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_LT((w->jointPositions(k) - startPose(k == 0 ? "left" : "right")).cwiseAbs().maxCoeff(), 1e-3);
    EXPECT_LT(w->jointVelocities(k).cwiseAbs().maxCoeff(), 1e-3);
    // Gravity on the shoulder's pitch: compensated by the servo, not free.
    EXPECT_GT(std::abs(w->jointEfforts(k)[1]), 1.0);
  }
  EXPECT_NEAR(w->simTime(), 0.5, 1e-9);
}

TEST(MujocoWorld, ClosedFingersHoldTheTool) {
  auto w = makeWorld();
  double t = 0.0;
  run(*w, t, 0.5);
  EXPECT_TRUE(w->gripping(0));
  EXPECT_FALSE(w->gripping(1));
  // Squeezed: the pads stop at the tool (18.9 mm, less the contacts' penetration), not at 16 mm.
  EXPECT_NEAR(w->fingerDistance(), 0.0189, 3e-4);
  const double force = w->gripForce();
  EXPECT_GT(force, 20.0);
  EXPECT_LT(force, 2.0 * w->config().grip_force_limit + 5.0);
  const double theta = w->snapshotTool().theta;
  run(*w, t, 0.5);
  EXPECT_LT(std::abs(w->snapshotTool().theta - theta), 1e-3);
  EXPECT_LT(w->toolOffset().norm(), 1e-3);
  // The wrench carries the tool's weight.
  EXPECT_NEAR(w->endpointWrench(0)[2], -0.024 * 9.81, 1e-6);
}

TEST(MujocoWorld, SetToolAngleAtRest) {
  auto w = makeWorld();
  w->setToolAngle(0.7);
  EXPECT_NEAR(w->snapshotTool().theta, 0.7, 1e-9);
  EXPECT_NEAR(w->snapshotTool().omega, 0.0, 1e-9);
  double t = 0.0;
  run(*w, t, 0.3);
  EXPECT_NEAR(w->snapshotTool().theta, 0.7, 2e-3);
  EXPECT_THROW(w->setToolAngle(NAN), std::invalid_argument);
}

TEST(MujocoWorld, PivotingEmergesAndGrowsWithTheOpening) {
  const double held = swingOpenStop(*makeWorld(), kClosed);
  const double narrow = swingOpenStop(*makeWorld(), 0.0175);
  const double wide = swingOpenStop(*makeWorld(), 0.0183);
  std::printf("turned: held %.4f, d 17.5 mm %.4f, d 18.3 mm %.4f rad\n", held, narrow, wide);
  EXPECT_LT(std::abs(held), 0.02);
  EXPECT_GT(std::abs(narrow), 0.05);
  EXPECT_GT(std::abs(wide), 1.5 * std::abs(narrow));
  // The same direction: the tool lags the swing.
  EXPECT_GT(narrow * wide, 0.0);
}

TEST(MujocoWorld, Deterministic) {
  const double a = swingOpenStop(*makeWorld(), 0.0179);
  const double b = swingOpenStop(*makeWorld(), 0.0179);
  EXPECT_EQ(a, b);
}

TEST(MujocoWorld, RefusesBadSettings) {
  MujocoWorldConfig c;
  c.pad_shape = "cone";
  EXPECT_THROW(makeWorld(c), std::invalid_argument);
  c = MujocoWorldConfig{};
  c.finger_stiffness = 1e7;  // too stiff for an explicit servo at 0.5 ms
  EXPECT_THROW(makeWorld(c), std::invalid_argument);
  c = MujocoWorldConfig{};
  c.tool_length = 0.1;  // does not reach the pads at r = 0.084
  EXPECT_THROW(makeWorld(c), std::invalid_argument);
}

TEST(MujocoWorld, BoxPadsAlsoHold) {
  MujocoWorldConfig c;
  c.pad_shape = "box";
  c.pad_size = 0.005;
  auto w = makeWorld(c);
  double t = 0.0;
  run(*w, t, 0.5);
  EXPECT_TRUE(w->gripping(0));
  EXPECT_LT(std::abs(w->snapshotTool().theta), 1e-3);
}

TEST(MujocoWorld, RegraspSlidesTheToolAlongItselfBetweenThePads) {
  auto w = makeWorld();
  double t = 0.0;
  w->setToolAngle(0.4);
  run(*w, t, 0.3);
  const ToolSnapshot before = w->snapshotTool();
  EXPECT_NEAR(before.radius, 0.084, 1e-3);
  const Eigen::Vector3d torque_before = w->endpointWrench(0).tail<3>();
  const RegraspResult r = w->regrasp(0.01);
  ASSERT_TRUE(r.success) << r.message;
  // 1e-6: the state read after a step lags its last substep (the tool creeps ~1e-7 m in it).
  EXPECT_NEAR(r.radius, before.radius + 0.01, 1e-6);
  EXPECT_NEAR(w->snapshotTool().radius, before.radius + 0.01, 1e-6);
  EXPECT_NEAR(w->snapshotTool().theta, before.theta, 1e-9);
  // The tool's frame (the first grip point) is now 10 mm from the pads, along the tool.
  EXPECT_NEAR(w->toolOffset().norm(), 0.01, 1e-3);
  // The weight's lever follows the centre of mass (the pivot axis is vertical).
  EXPECT_NEAR((w->endpointWrench(0).tail<3>() - torque_before).norm(), 0.024 * 9.81 * 0.01, 1e-4);
  // Still squeezed and held where it was: the contact point moved, not the tool's angle.
  run(*w, t, 0.5);
  EXPECT_TRUE(w->gripping(0));
  EXPECT_NEAR(w->snapshotTool().theta, before.theta, 2e-3);
  EXPECT_NEAR(w->snapshotTool().radius, before.radius + 0.01, 1e-3);
  EXPECT_GT(w->gripForce(), 20.0);
}

TEST(MujocoWorld, RegraspRefusesBadShiftsPadsOffTheToolAndATurningTool) {
  auto w = makeWorld();
  double t = 0.0;
  run(*w, t, 0.3);
  const double r0 = w->snapshotTool().radius;
  // NaN, r <= 0, and the pads past the tool's end (0.125 m from the centre of mass, less the pad).
  for (double shift : {std::nan(""), kInf, -0.1, 0.04}) {
    const RegraspResult r = w->regrasp(shift);
    EXPECT_FALSE(r.success) << shift;
    EXPECT_NEAR(r.radius, r0, 1e-6) << shift;  // the tool creeps a little along itself meanwhile
    EXPECT_NEAR(w->snapshotTool().radius, r0, 1e-6) << shift;
  }
  EXPECT_NE(w->regrasp(0.04).message.find("leave the tool"), std::string::npos) << w->regrasp(0.04).message;
  EXPECT_TRUE(w->regrasp(0.03).success) << "r 0.114 + 4 mm pads stay on the 0.125 m half-length";
  ASSERT_TRUE(w->regrasp(-0.03).success);
  // Turning in the grip (the kick of a stop): refused.
  w->kickTool(3.0);
  const RegraspResult turning = w->regrasp(0.01);
  EXPECT_FALSE(turning.success);
  EXPECT_NE(turning.message.find("moves in the grip"), std::string::npos) << turning.message;
}

TEST(MujocoWorld, PadForceIsTheContactsNormalForceAndZeroOffTheTool) {
  auto w = makeWorld();
  double t = 0.0;
  run(*w, t, 0.3);
  // Closed on the tool: each finger's servo pushes at its 35 N clamp.
  EXPECT_DOUBLE_EQ(w->padForce(0), w->gripForce() / 2.0);
  EXPECT_GT(w->padForce(0), 30.0);
  EXPECT_LT(w->padForce(0), 36.0);
  EXPECT_DOUBLE_EQ(w->padForce(1), 0.0);
  // 0.4 mm of squeeze: each servo 0.2 mm short of its target, less the contact's penetration.
  w->limb(0).gripper->handle(65538, "go", "{\"position\": " + std::to_string((0.0185 - kClosed) / kMetresPerPercent) + "}", t);
  run(*w, t, 0.5);
  const double light = w->padForce(0);
  std::printf("pad force at 18.5 mm: %.3f N\n", light);
  EXPECT_GT(light, 3.0);
  EXPECT_LT(light, 0.2e-3 * w->config().finger_stiffness);
  // Far wider than the tool (which can wedge between the pads tilted, up to its 27.5 mm diagonal
  // across): it falls out, nothing presses on the pads.
  w->limb(0).gripper->handle(65538, "go", "{\"position\": " + std::to_string((0.040 - kClosed) / kMetresPerPercent) + "}", t);
  run(*w, t, 0.5);
  EXPECT_DOUBLE_EQ(w->padForce(0), 0.0);
}
