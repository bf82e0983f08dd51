// The simulated limb's joint controller: modes, timeout, limits, finite acceleration (sim/sim_arm.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "baxter_pivoting/sim/sim_arm.h"

using namespace baxter_pivoting;

// ---- arm --------------------------------------------------------------------------------------
namespace {
SimArmConfig twoJointArm(double accel = 10.0) {
  SimArmConfig c;
  c.names = {"a", "b"};
  c.limits = {{-1.0, 1.0, 1.5}, {-2.0, 2.0, 4.0}};
  c.max_acceleration = {accel, accel};
  return c;
}
void runArm(SimArm& arm, double t0, double t1, double dt = 1e-3, bool enabled = true) {
  for (double t = t0 + dt; t <= t1 + 1e-9; t += dt) arm.step(dt, t, enabled);
}
}  // namespace

TEST(SimArm, VelocityCommandRampsAtTheAccelerationLimit) {
  SimArm arm(twoJointArm(10.0), Eigen::Vector2d(0.0, 0.0));
  ASSERT_EQ(arm.command(kVelocityMode, {"a"}, {0.5}, 0.0), "");
  runArm(arm, 0.0, 0.02);
  EXPECT_NEAR(arm.qd()[0], 0.2, 1e-9) << "10 rad/s^2 for 20 ms";
  EXPECT_NEAR(arm.qdd()[0], 10.0, 1e-6);
  ASSERT_EQ(arm.command(kVelocityMode, {"a"}, {0.5}, 0.1), "");
  runArm(arm, 0.02, 0.15);
  EXPECT_NEAR(arm.qd()[0], 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(arm.qd()[1], 0.0);
  // q = area under the trapezoid: ramp 0.05 s (0.0125 rad) then 0.1 s at 0.5 rad/s.
  EXPECT_NEAR(arm.q()[0], 0.0125 + 0.5 * 0.1, 1e-6);
}

TEST(SimArm, StaleVelocityCommandStopsTheArm) {
  SimArm arm(twoJointArm(100.0), Eigen::Vector2d(0.0, 0.0));
  ASSERT_EQ(arm.command(kVelocityMode, {"a", "b"}, {0.5, -0.5}, 0.0), "");
  runArm(arm, 0.0, 0.19);
  EXPECT_NEAR(arm.qd()[0], 0.5, 1e-9) << "still inside the 0.2 s timeout";
  runArm(arm, 0.19, 0.3);
  EXPECT_DOUBLE_EQ(arm.qd()[0], 0.0);
  EXPECT_DOUBLE_EQ(arm.qd()[1], 0.0);
  EXPECT_EQ(arm.mode(), kPositionMode) << "back to holding position, as on the robot";
  const Eigen::VectorXd held = arm.q();
  runArm(arm, 0.3, 1.0);
  EXPECT_NEAR((arm.q() - held).norm(), 0.0, 1e-12);
}

TEST(SimArm, CommandTimeoutIsSettable) {
  SimArm arm(twoJointArm(100.0), Eigen::Vector2d(0.0, 0.0));
  EXPECT_FALSE(arm.setCommandTimeout(0.0));
  EXPECT_FALSE(arm.setCommandTimeout(NAN));
  ASSERT_TRUE(arm.setCommandTimeout(0.5));
  ASSERT_EQ(arm.command(kVelocityMode, {"a"}, {0.2}, 0.0), "");
  runArm(arm, 0.0, 0.45);
  EXPECT_NEAR(arm.qd()[0], 0.2, 1e-9);
  runArm(arm, 0.45, 0.6);
  EXPECT_DOUBLE_EQ(arm.qd()[0], 0.0);
}

TEST(SimArm, LimitsAreNeverExceeded) {
  SimArm arm(twoJointArm(50.0), Eigen::Vector2d(0.9, -1.9));
  double max_speed = 0.0;
  for (double t = 0.0; t < 1.0; t += 1e-3) {
    ASSERT_EQ(arm.command(kVelocityMode, {"a", "b"}, {5.0, -9.0}, t), "");
    arm.step(1e-3, t + 1e-3, true);
    ASSERT_LE(arm.q()[0], 1.0);
    ASSERT_GE(arm.q()[1], -2.0);
    max_speed = std::max(max_speed, std::abs(arm.qd()[0]));
  }
  EXPECT_DOUBLE_EQ(arm.q()[0], 1.0);
  EXPECT_DOUBLE_EQ(arm.q()[1], -2.0);
  EXPECT_LE(max_speed, 1.5);
  // A position target beyond the limit is clamped.
  ASSERT_EQ(arm.command(kPositionMode, {"a"}, {3.0}, 1.0), "");
  runArm(arm, 1.0, 2.0);
  EXPECT_DOUBLE_EQ(arm.q()[0], 1.0);
}

TEST(SimArm, PositionModeReachesTargetWithoutOvershoot) {
  SimArm arm(twoJointArm(5.0), Eigen::Vector2d(0.0, 0.0));
  ASSERT_TRUE(arm.setSpeedRatio(1.0));
  ASSERT_EQ(arm.command(kPositionMode, {"b", "a"}, {-0.5, 0.4}, 0.0), "");
  double peak = 0.0;
  for (double t = 1e-3; t < 3.0; t += 1e-3) {
    arm.step(1e-3, t, true);
    peak = std::max(peak, arm.q()[0]);
  }
  EXPECT_NEAR(arm.q()[0], 0.4, 1e-9);
  EXPECT_NEAR(arm.q()[1], -0.5, 1e-9);
  EXPECT_LE(peak, 0.4 + 1e-6);
  EXPECT_DOUBLE_EQ(arm.qd()[0], 0.0);
}

TEST(SimArm, BadCommandsAreDroppedAndChangeNothing) {
  SimArm arm(twoJointArm(), Eigen::Vector2d(0.1, 0.2));
  EXPECT_NE(arm.command(kVelocityMode, {"a", "b"}, {0.1}, 0.0), "");
  EXPECT_NE(arm.command(kVelocityMode, {"a"}, {NAN}, 0.0), "");
  EXPECT_NE(arm.command(kVelocityMode, {"a", "c"}, {0.1, 0.1}, 0.0), "");
  EXPECT_NE(arm.command(kVelocityMode, {"a", "a"}, {0.1, 0.1}, 0.0), "");
  EXPECT_NE(arm.command(kTorqueMode, {"a"}, {0.1}, 0.0), "");
  EXPECT_NE(arm.command(7, {"a"}, {0.1}, 0.0), "");
  EXPECT_NE(arm.command(kPositionMode, {}, {}, 0.0), "");
  runArm(arm, 0.0, 0.5);
  EXPECT_DOUBLE_EQ(arm.q()[0], 0.1);
  EXPECT_DOUBLE_EQ(arm.q()[1], 0.2);
  EXPECT_EQ(arm.mode(), kPositionMode);
}

TEST(SimArm, DisabledMeansNothingMovesAndNoLungeAfterwards) {
  SimArm arm(twoJointArm(), Eigen::Vector2d(0.0, 0.0));
  ASSERT_EQ(arm.command(kPositionMode, {"a"}, {0.8}, 0.0), "");
  runArm(arm, 0.0, 0.5, 1e-3, false);
  EXPECT_DOUBLE_EQ(arm.q()[0], 0.0);
  runArm(arm, 0.5, 1.5, 1e-3, true);
  EXPECT_DOUBLE_EQ(arm.q()[0], 0.0) << "the old goal was dropped on disable";
}

TEST(SimArm, VelocityErrorScaleHasTheConfiguredSpread) {
  auto cfg = twoJointArm(1000.0);
  cfg.velocity_error_sigma = 0.05;
  SimArm arm(cfg, Eigen::Vector2d(0.0, 0.0));
  const int n = 3000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = k * 1.0;  // each command starts a new session: the last one timed out
    ASSERT_EQ(arm.command(kVelocityMode, {"b"}, {0.1}, t), "");
    arm.step(1e-3, t + 0.5, true);  // stale: stopping
    arm.step(1e-3, t + 0.501, true);
    const double s = arm.velocityScale();
    sum += s;
    sum2 += s * s;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.0, 0.005);
  EXPECT_NEAR(sd, 0.05, 0.004);
}

TEST(SimArm, PositionModeIsSmoothedRawPositionModeIsNot) {
  SimArmConfig c = twoJointArm(400.0);
  c.position_acceleration = 4.0;
  // Position mode: even a distant target is approached at position_acceleration only.
  SimArm smooth(c, Eigen::Vector2d(0.0, 0.0));
  ASSERT_TRUE(smooth.setSpeedRatio(1.0));
  ASSERT_EQ(smooth.command(kPositionMode, {"a"}, {0.5}, 0.0), "");
  double peak = 0.0;
  for (double t = 1e-3; t < 2.0; t += 1e-3) {
    const double v_before = smooth.qd()[0];
    smooth.step(1e-3, t, true);
    // The step that settles exactly on the target drops the last few mrad/s at once.
    if (smooth.q()[0] == 0.5) EXPECT_LE(std::abs(v_before), 3.0 * 4.0 * 1e-3 + 1e-9);
    else peak = std::max(peak, std::abs(smooth.qdd()[0]));
  }
  EXPECT_NEAR(smooth.q()[0], 0.5, 1e-9);
  EXPECT_LE(peak, 4.0 + 1e-6);
  // Raw position mode goes straight to the joint controller: the joint's own 400 rad/s^2.
  SimArm raw(c, Eigen::Vector2d(0.0, 0.0));
  ASSERT_TRUE(raw.setSpeedRatio(1.0));
  ASSERT_EQ(raw.command(kRawPositionMode, {"a"}, {0.5}, 0.0), "");
  raw.step(1e-3, 1e-3, true);
  EXPECT_NEAR(raw.qdd()[0], 400.0, 1e-6);
  // A stop after a stale velocity command is not smoothed either.
  SimArm stop(c, Eigen::Vector2d(0.0, 0.0));
  ASSERT_EQ(stop.command(kVelocityMode, {"a"}, {1.0}, 0.0), "");
  for (double t = 1e-3; t < 0.19; t += 1e-3) stop.step(1e-3, t, true);
  ASSERT_NEAR(stop.qd()[0], 1.0, 1e-9);
  for (double t = 0.19; t < 0.2055; t += 1e-3) stop.step(1e-3, t, true);
  EXPECT_DOUBLE_EQ(stop.qd()[0], 0.0) << "stopped at 400 rad/s^2 within ~3 ms of the timeout";
  // Invalid setting.
  c.position_acceleration = 0.0;
  EXPECT_THROW(SimArm(c, Eigen::Vector2d(0.0, 0.0)), std::invalid_argument);
}
