// The simulated Baxter's ROS-free models: the gripper protocol and finger motion, the limb's joint
// controller (modes, timeout, limits, finite acceleration) and the JSON of gripper commands.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "baxter_pivoting/flat_json.h"
#include "baxter_pivoting/sim_arm.h"
#include "baxter_pivoting/sim_gripper.h"

using namespace baxter_pivoting;

// ---- flat JSON ---------------------------------------------------------------------------------
TEST(FlatJson, ParsesBaxterGripperArgs) {
  std::map<std::string, double> v;
  std::string err;
  ASSERT_TRUE(parseFlatJsonNumbers("{\"position\": 42.5}", &v, &err)) << err;
  EXPECT_DOUBLE_EQ(v.at("position"), 42.5);
  ASSERT_TRUE(parseFlatJsonNumbers(" {\"velocity\":50.0, \"moving_force\": 40, \"dead_zone\": 5e0 } ", &v, &err));
  EXPECT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v.at("dead_zone"), 5.0);
  ASSERT_TRUE(parseFlatJsonNumbers("", &v, &err));
  EXPECT_TRUE(v.empty());
  ASSERT_TRUE(parseFlatJsonNumbers("{}", &v, &err));
}

TEST(FlatJson, RejectsAnythingElse) {
  std::map<std::string, double> v;
  std::string err;
  for (const char* bad : {"position: 3", "{\"position\": \"3\"}", "{\"position\": nan}", "{\"position\": 1e999}",
                          "{\"position\": 3", "{\"position\": 3} x", "{\"a\": {\"b\": 1}}", "[1, 2]",
                          "{\"position\": true}", "{position: 3}"}) {
    err.clear();
    EXPECT_FALSE(parseFlatJsonNumbers(bad, &v, &err)) << bad;
    EXPECT_FALSE(err.empty()) << bad;
  }
}

// ---- gripper ----------------------------------------------------------------------------------
namespace {
SimGripperConfig quietGripper() {
  SimGripperConfig c;
  c.finger_sigma = 0.0;
  c.latency = 0.05;
  c.max_speed = 200.0;  // 100 %/s at the default velocity 50
  c.calibration_time = 0.5;
  return c;
}
// Steps the gripper from t0 to t1 at 1 kHz.
void run(SimGripper& g, double t0, double t1) {
  for (double t = t0; t <= t1 + 1e-9; t += 1e-3) g.step(t, true);
}
}  // namespace

TEST(SimGripper, GoBeforeCalibrationIsIgnored) {
  SimGripper g(quietGripper());
  g.step(0.0, true);
  const auto r = g.handle(65538, "go", "{\"position\": 50}", 0.0);
  EXPECT_EQ(r.status, GripperCommandStatus::kIgnored);
  run(g, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(g.position(), 0.0);
  EXPECT_FALSE(g.moving());
}

TEST(SimGripper, CalibrateThenGoMovesWithFiniteSpeed) {
  SimGripper g(quietGripper());
  g.step(0.0, true);
  ASSERT_EQ(g.handle(65538, "calibrate", "", 0.0).status, GripperCommandStatus::kAccepted);
  EXPECT_FALSE(g.calibrated());
  EXPECT_TRUE(g.moving());
  run(g, 0.0, 0.6);
  EXPECT_TRUE(g.calibrated());
  EXPECT_TRUE(g.ready());
  ASSERT_EQ(g.handle(65538, "go", "{\"position\": 50.0}", 0.6).status, GripperCommandStatus::kAccepted);
  EXPECT_TRUE(g.moving());
  EXPECT_FALSE(g.ready());
  run(g, 0.6, 0.64);  // inside the latency: not moved yet
  EXPECT_DOUBLE_EQ(g.position(), 0.0);
  run(g, 0.641, 0.9);  // 0.25 s of motion at 100 %/s
  EXPECT_NEAR(g.position(), 25.0, 0.5);
  EXPECT_TRUE(g.moving());
  run(g, 0.901, 1.3);
  EXPECT_DOUBLE_EQ(g.position(), 50.0);
  EXPECT_FALSE(g.moving());
  EXPECT_NEAR(g.fingerDistance(), 0.016 + 50 * 0.0004167, 1e-12);
}

TEST(SimGripper, WrongIdAndBadArgsChangeNothing) {
  auto cfg = quietGripper();
  cfg.start_calibrated = true;
  SimGripper g(cfg);
  g.step(0.0, true);
  EXPECT_EQ(g.handle(131073, "go", "{\"position\": 50}", 0.0).status, GripperCommandStatus::kIgnored);
  EXPECT_EQ(g.handle(65538, "go", "not json", 0.0).status, GripperCommandStatus::kRejected);
  EXPECT_EQ(g.handle(65538, "go", "{\"position\": 101}", 0.0).status, GripperCommandStatus::kRejected);
  EXPECT_EQ(g.handle(65538, "go", "{\"position\": -1}", 0.0).status, GripperCommandStatus::kRejected);
  EXPECT_EQ(g.handle(65538, "go", "{\"speed\": 10}", 0.0).status, GripperCommandStatus::kRejected);
  EXPECT_EQ(g.handle(65538, "configure", "{\"velocity\": 150}", 0.0).status, GripperCommandStatus::kRejected);
  EXPECT_EQ(g.handle(65538, "configure", "{\"velocity\": 20, \"bogus\": 1}", 0.0).status,
            GripperCommandStatus::kRejected);
  EXPECT_DOUBLE_EQ(g.velocity(), 50.0) << "a rejected configure changes nothing";
  run(g, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(g.position(), 0.0);
  EXPECT_FALSE(g.moving());
}

TEST(SimGripper, ConfigureVelocityAndStop) {
  auto cfg = quietGripper();
  cfg.start_calibrated = true;
  cfg.latency = 0.0;
  SimGripper g(cfg);
  g.step(0.0, true);
  ASSERT_EQ(g.handle(65538, "configure", "{\"velocity\": 100.0, \"dead_zone\": 2.0}", 0.0).status,
            GripperCommandStatus::kAccepted);
  EXPECT_DOUBLE_EQ(g.deadZone(), 2.0);
  ASSERT_EQ(g.handle(65538, "go", "{\"position\": 100}", 0.0).status, GripperCommandStatus::kAccepted);
  run(g, 0.001, 0.1);  // 200 %/s
  EXPECT_NEAR(g.position(), 20.0, 0.5);
  ASSERT_EQ(g.handle(65538, "stop", "", 0.1).status, GripperCommandStatus::kAccepted);
  const double stopped_at = g.position();
  EXPECT_FALSE(g.moving());
  run(g, 0.101, 0.5);
  EXPECT_DOUBLE_EQ(g.position(), stopped_at);
}

TEST(SimGripper, DisabledRobotFreezesTheFingers) {
  auto cfg = quietGripper();
  cfg.start_calibrated = true;
  cfg.latency = 0.0;
  SimGripper g(cfg);
  g.step(0.0, true);
  ASSERT_EQ(g.handle(65538, "go", "{\"position\": 100}", 0.0).status, GripperCommandStatus::kAccepted);
  for (double t = 0.001; t < 0.5; t += 1e-3) g.step(t, false);
  EXPECT_DOUBLE_EQ(g.position(), 0.0);
}

TEST(SimGripper, FingerErrorHasTheConfiguredSpread) {
  auto cfg = quietGripper();
  cfg.finger_sigma = 0.0005;
  cfg.start_calibrated = true;
  cfg.latency = 0.0;
  cfg.max_speed = 1e6;  // every go arrives within one step
  SimGripper g(cfg);
  g.step(0.0, true);
  const int n = 4000;
  double sum = 0.0, sum2 = 0.0, t = 0.0;
  for (int k = 0; k < n; ++k) {
    const double p = (k % 2) ? 5.0 : 6.0;
    ASSERT_EQ(g.handle(65538, "go", "{\"position\": " + std::to_string(p) + "}", t).status,
              GripperCommandStatus::kAccepted);
    t += 1e-3;
    g.step(t, true);
    ASSERT_DOUBLE_EQ(g.position(), p);
    const double e = g.fingerDistance() - g.nominalDistance();
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 3.0 * 0.0005 / std::sqrt(n) * 1.5);
  EXPECT_NEAR(sd, 0.0005, 0.0005 * 0.06);
}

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
