// The simulated limb's joint controller: modes, timeout, limits, finite acceleration, and torque
// mode through Baxter's arm dynamics with and without gravity compensation (sim/sim_arm.h).
#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "baxter_pivoting/sim/sim_arm.h"
#include "baxter_pivoting/testing/baxter_arm.h"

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

// ---- torque mode --------------------------------------------------------------------------------
namespace {
const Eigen::Vector3d kG(0.0, 0.0, -9.81);
constexpr int kW2 = 6;

// Baxter's left arm (urdf/baxter_arms.urdf) at the executor's start pose, its dynamics attached.
struct TorqueArm {
  explicit TorqueArm(double damping = 0.7, Eigen::VectorXd q0 = baxter_pivoting::testing::executorStartPose())
      : dynamics(ArmDynamics::fromUrdf(baxter_pivoting::testing::baxterUrdf(), "base", "left_gripper")),
        arm(config(dynamics, damping), q0) {
    arm.attachDynamics(&dynamics, kG);
  }
  static SimArmConfig config(const ArmDynamics& d, double damping) {
    SimArmConfig c;
    c.names = d.jointNames();
    c.limits = d.kinematics().limits();
    c.max_acceleration = {10, 10, 10, 10, 20, 20, 20};  // sim.yaml's
    c.joint_damping = damping;
    return c;
  }
  // Streams `tau` on `names` at 1 kHz from t0 to t1 (a command every step, as joint_torque_springs
  // does), optionally suppressing gravity compensation all the while.
  void stream(const std::vector<std::string>& names, const std::vector<double>& tau, double t0, double t1,
              bool suppress = false) {
    for (double t = t0 + 1e-3; t <= t1 + 1e-9; t += 1e-3) {
      ASSERT_EQ(arm.command(kTorqueMode, names, tau, t - 1e-3), "");
      if (suppress) arm.suppressGravityCompensation(t - 1e-3);
      arm.step(1e-3, t, true);
    }
  }
  const std::string& w2() const { return dynamics.jointNames()[kW2]; }
  ArmDynamics dynamics;
  SimArm arm;
};
}  // namespace

TEST(SimArmTorque, ZeroTorqueWithGravityCompensationHoldsStill) {
  TorqueArm t;
  const Eigen::VectorXd q0 = t.arm.q();
  t.stream(t.dynamics.jointNames(), std::vector<double>(7, 0.0), 0.0, 0.15);
  EXPECT_EQ(t.arm.mode(), kTorqueMode);
  EXPECT_LT((t.arm.q() - q0).cwiseAbs().maxCoeff(), 1e-12) << "gravity compensation cancels gravity";
  EXPECT_LT(t.arm.qd().cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SimArmTorque, TorqueStepOnW2AcceleratesAsTheMassMatrixSays) {
  // Undamped, the first milliseconds are pure rigid-body dynamics: q - q0 = 0.5 M^-1 tau t^2 for
  // every joint (a torque on w2 alone moves the others too, through M's coupling).
  TorqueArm t(0.0);
  const Eigen::VectorXd q0 = t.arm.q();
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(7);
  tau[kW2] = 0.5;
  const Eigen::VectorXd a = t.dynamics.massMatrix(q0).ldlt().solve(tau);
  ASSERT_GT(a[kW2], 1.0) << "w2 carries only the hand: a light joint";
  t.stream({t.w2()}, {0.5}, 0.0, 0.001);
  EXPECT_NEAR(t.arm.qdd()[kW2], a[kW2], 1e-9 * a[kW2]) << "the first step: exactly M^-1 tau";
  t.stream({t.w2()}, {0.5}, 0.001, 0.005);
  const double time = 0.005;
  EXPECT_NEAR(t.arm.q()[kW2] - q0[kW2], 0.5 * a[kW2] * time * time, 0.01 * 0.5 * a[kW2] * time * time);
  EXPECT_NEAR(t.arm.qd()[kW2], a[kW2] * time, 0.01 * a[kW2] * time);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(t.arm.q()[i] - q0[i], 0.5 * a[i] * time * time, 0.02 * 0.5 * a.cwiseAbs().maxCoeff() * time * time)
        << "joint " << i;
  EXPECT_DOUBLE_EQ(t.arm.commandedTorques()[0], 0.0) << "joints not named get no torque";
}

TEST(SimArmTorque, DampingSetsTheTerminalVelocity) {
  // With the URDF's 0.7 N m s/rad on every joint, a steady torque tau on w2 ends in w2 turning at
  // tau / b and the other joints still (B^-1 tau); the implicit damping keeps the light wrist
  // stable at 1 kHz on the way.
  TorqueArm t;
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(7);
  tau[kW2] = 0.5;
  const Eigen::MatrixXd m = t.dynamics.massMatrix(t.arm.q());
  const double first = (m + 1e-3 * 0.7 * Eigen::MatrixXd::Identity(7, 7)).ldlt().solve(tau)[kW2];
  t.stream({t.w2()}, {0.5}, 0.0, 0.001);
  EXPECT_NEAR(t.arm.qdd()[kW2], first, 1e-9 * first);
  double peak = 0.0;
  for (double t0 = 0.001; t0 < 0.5; t0 += 0.001) {
    t.stream({t.w2()}, {0.5}, t0, t0 + 0.001);
    peak = std::max(peak, t.arm.qd()[kW2]);
  }
  EXPECT_NEAR(t.arm.qd()[kW2], 0.5 / 0.7, 0.02 * 0.5 / 0.7);
  EXPECT_LE(peak, 0.5 / 0.7 * 1.05) << "no ringing";
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(t.arm.qd()[i]), 0.02) << "joint " << i;
}

TEST(SimArmTorque, SuppressedCompensationLetsTheArmFallAsMInverseGSays) {
  TorqueArm t(0.0);
  const Eigen::VectorXd q0 = t.arm.q();
  const Eigen::VectorXd a = -t.dynamics.massMatrix(q0).ldlt().solve(t.dynamics.gravityTorques(q0, kG));
  ASSERT_GT(a.norm(), 1.0);
  t.stream(t.dynamics.jointNames(), std::vector<double>(7, 0.0), 0.0, 0.004, true);
  const double time = 0.004;
  for (int i = 0; i < 7; ++i)
    EXPECT_NEAR(t.arm.q()[i] - q0[i], 0.5 * a[i] * time * time, 0.02 * 0.5 * a.cwiseAbs().maxCoeff() * time * time)
        << "joint " << i;
  // The potential energy drops: the arm sags.
  EXPECT_LT(t.dynamics.potentialEnergy(t.arm.q(), kG), t.dynamics.potentialEnergy(q0, kG));
  // One message suppresses compensation for gravity_suppress_window (0.2 s), then it comes back.
  EXPECT_FALSE(t.arm.gravityCompensated(0.003 + 0.19));
  EXPECT_TRUE(t.arm.gravityCompensated(0.003 + 0.21));
  TorqueArm fresh;
  EXPECT_TRUE(fresh.arm.gravityCompensated(0.0)) << "compensated from the start";
}

TEST(SimArmTorque, CompensationComesBackAfterTheSuppressWindow) {
  // Suppressed once at t = 0: the arm sags and gathers kinetic energy for 0.2 s; then compensation
  // is back, and with no torque commanded only the damping works on it (the Coriolis terms do no
  // work), so the kinetic energy only falls.
  TorqueArm t;
  const auto kinetic = [&t] { return 0.5 * t.arm.qd().dot(t.dynamics.massMatrix(t.arm.q()) * t.arm.qd()); };
  t.arm.suppressGravityCompensation(0.0);
  t.stream(t.dynamics.jointNames(), std::vector<double>(7, 0.0), 0.0, 0.15);
  const double sagging = kinetic();
  EXPECT_GT(t.arm.qd().cwiseAbs().maxCoeff(), 0.05) << "sagging while suppressed";
  t.stream(t.dynamics.jointNames(), std::vector<double>(7, 0.0), 0.15, 0.2);
  EXPECT_GT(kinetic(), sagging) << "still falling until the window ends";
  t.stream(t.dynamics.jointNames(), std::vector<double>(7, 0.0), 0.2, 0.202);
  double previous = kinetic();
  for (double t0 = 0.202; t0 < 0.6; t0 += 0.001) {
    t.stream(t.dynamics.jointNames(), std::vector<double>(7, 0.0), t0, t0 + 0.001);
    ASSERT_LE(kinetic(), previous * (1.0 + 1e-6) + 1e-12) << "at " << t0 << " s";
    previous = kinetic();
  }
  EXPECT_LT(previous, 0.9 * sagging);
}

TEST(SimArmTorque, StaleTorqueCommandStopsTheArmAndHoldsPosition) {
  TorqueArm t;
  t.stream({t.w2()}, {0.5}, 0.0, 0.1);
  ASSERT_GT(t.arm.qd()[kW2], 0.3);
  // The last command was at 0.099 s: still torque mode up to the 0.2 s timeout, coasting (damped).
  runArm(t.arm, 0.1, 0.29);
  EXPECT_EQ(t.arm.mode(), kTorqueMode);
  EXPECT_GT(t.arm.qd()[kW2], 0.1) << "0.5 N m is still applied inside the timeout";
  // Then it stops at the joints' max_acceleration (20 rad/s^2: < 40 ms) and holds position.
  runArm(t.arm, 0.29, 0.36);
  EXPECT_EQ(t.arm.mode(), kPositionMode);
  EXPECT_DOUBLE_EQ(t.arm.qd().cwiseAbs().maxCoeff(), 0.0);
  const Eigen::VectorXd held = t.arm.q();
  runArm(t.arm, 0.36, 1.0);
  EXPECT_NEAR((t.arm.q() - held).norm(), 0.0, 1e-12);
  // Torque mode resumes with the next torque command.
  ASSERT_EQ(t.arm.command(kTorqueMode, {t.w2()}, {0.5}, 1.0), "");
  t.arm.step(1e-3, 1.001, true);
  EXPECT_EQ(t.arm.mode(), kTorqueMode);
  EXPECT_GT(t.arm.qd()[kW2], 0.0);
}

TEST(SimArmTorque, CommandsAreClampedToTheEffortLimits) {
  TorqueArm t(0.0), limit(0.0);
  t.stream({t.w2(), t.dynamics.jointNames()[1]}, {100.0, -1000.0}, 0.0, 0.001);
  EXPECT_DOUBLE_EQ(t.arm.commandedTorques()[kW2], 15.0) << "w2's URDF effort";
  EXPECT_DOUBLE_EQ(t.arm.commandedTorques()[1], -100.0) << "s1's URDF effort";
  limit.stream({t.w2(), t.dynamics.jointNames()[1]}, {15.0, -100.0}, 0.0, 0.001);
  EXPECT_NEAR((t.arm.q() - limit.arm.q()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((t.arm.qd() - limit.arm.qd()).norm(), 0.0, 1e-15);
}

TEST(SimArmTorque, JointLimitsStillBind) {
  Eigen::VectorXd q0 = baxter_pivoting::testing::executorStartPose();
  q0[kW2] = 3.0;  // 59 mrad below w2's upper limit
  TorqueArm t(0.7, q0);
  const JointLimits lim = t.arm.config().limits[kW2];
  double max_q = -1e9, max_v = 0.0;
  for (double t0 = 0.0; t0 < 0.5; t0 += 0.001) {
    t.stream({t.w2()}, {15.0}, t0, t0 + 0.001);  // undamped 15 N m would pass 4 rad/s in ms
    max_q = std::max(max_q, t.arm.q()[kW2]);
    max_v = std::max(max_v, std::abs(t.arm.qd()[kW2]));
  }
  EXPECT_LE(max_q, lim.upper);
  EXPECT_DOUBLE_EQ(t.arm.q()[kW2], lim.upper) << "stopped at the limit, pushed into it";
  EXPECT_DOUBLE_EQ(t.arm.qd()[kW2], 0.0);
  EXPECT_LE(max_v, lim.velocity) << "the URDF velocity limit";
  EXPECT_GT(max_v, 0.9 * lim.velocity) << "15 N m over 0.7 N m s/rad reaches it";
  // The stop takes w2's torque inside the joint: the rest of the arm is not spun by it.
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(t.arm.qd()[i]), 1e-3) << "joint " << i;
}

TEST(SimArmTorque, RefusedWithoutDynamicsAndOnAMismatchedModel) {
  SimArm bare(twoJointArm(), Eigen::Vector2d(0.0, 0.0));
  EXPECT_NE(bare.command(kTorqueMode, {"a"}, {0.1}, 0.0).find("dynamics"), std::string::npos);
  EXPECT_FALSE(bare.hasDynamics());
  const ArmDynamics d = ArmDynamics::fromUrdf(baxter_pivoting::testing::baxterUrdf(), "base", "left_gripper");
  EXPECT_THROW(bare.attachDynamics(&d, kG), std::invalid_argument);
  EXPECT_THROW(bare.attachDynamics(nullptr, kG), std::invalid_argument);
  TorqueArm t;
  EXPECT_NE(t.arm.command(kTorqueMode, {t.w2()}, {NAN}, 0.0), "");
  EXPECT_NE(t.arm.command(kTorqueMode, {"right_w2"}, {0.1}, 0.0), "");
  EXPECT_EQ(t.arm.mode(), kPositionMode);
}

TEST(SimArmTorque, DisabledNothingMovesAndTorqueModeEnds) {
  TorqueArm t;
  const Eigen::VectorXd q0 = t.arm.q();
  t.arm.suppressGravityCompensation(0.0);
  ASSERT_EQ(t.arm.command(kTorqueMode, {t.w2()}, {5.0}, 0.0), "");
  runArm(t.arm, 0.0, 0.1, 1e-3, false);
  EXPECT_DOUBLE_EQ((t.arm.q() - q0).norm(), 0.0);
  EXPECT_EQ(t.arm.mode(), kPositionMode) << "no torque lunge after re-enabling";
  runArm(t.arm, 0.1, 0.3, 1e-3, true);
  EXPECT_DOUBLE_EQ((t.arm.q() - q0).norm(), 0.0);
}

TEST(SimArmTorque, PositionModeAfterTorqueModeHoldsThere) {
  TorqueArm t;
  t.stream({t.w2()}, {0.5}, 0.0, 0.05);
  ASSERT_EQ(t.arm.command(kPositionMode, {t.dynamics.jointNames()[0]}, {t.arm.q()[0]}, 0.05), "");
  runArm(t.arm, 0.05, 2.0);
  EXPECT_EQ(t.arm.mode(), kPositionMode);
  EXPECT_DOUBLE_EQ(t.arm.qd().cwiseAbs().maxCoeff(), 0.0);
}
