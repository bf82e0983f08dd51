// ArmMotions and CommandCycle (arm_motions.h, arm_port.h) against a fake arm on a simulated clock:
// the arm moves at exactly the commanded velocity, or jumps to a commanded position.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "baxter_pivoting/execution/arm_motions.h"

using namespace baxter_pivoting;

namespace {

struct FakeArm : ArmPort {
  double t = 0.0;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2), qd = Eigen::VectorXd::Zero(2);
  bool velocity_mode = false;
  int position_commands = 0, velocity_commands = 0, checks = 0, cancel_after_checks = -1;
  std::vector<double> go;
  double finger = 0.0189;
  std::vector<double> sleeps;  ///< the clock after each sleep
  double stall_at = -1.0, stall = 0.0;  ///< one stall of `stall` s at the first sleep past stall_at

  double clock() override { return t; }
  void sleepUntil(double time) override {
    if (stall_at >= 0.0 && t >= stall_at) {
      t += stall;
      stall_at = -1.0;
    }
    while (t < time) {
      const double dt = std::min(1e-3, time - t);
      if (velocity_mode) q += dt * qd;
      t += dt;
    }
    sleeps.push_back(t);
  }
  void check() override {
    if (cancel_after_checks >= 0 && checks++ >= cancel_after_checks) throw SessionCancelled{};
  }
  JointReading joints() override { return {q, velocity_mode ? qd : Eigen::VectorXd::Zero(2), t}; }
  void commandVelocities(const Eigen::VectorXd& v) override {
    velocity_mode = true;
    qd = v;
    ++velocity_commands;
  }
  void commandPositions(const Eigen::VectorXd& p) override {
    velocity_mode = false;
    q = p;
    ++position_commands;
  }
  void setPositionSpeedRatio(double) override {}
  void gripperGo(double percent) override { go.push_back(percent); }
  double fingerDistance() override { return finger; }
  double cruiseAngle(double, double, double) override { return 0.0; }
  void enterStage(PivotStage) override {}
  void note(LogLevel, const std::string&) override {}
};

ArmMotionSettings settings() {
  ArmMotionSettings s;
  s.command_rate = 100.0;
  s.max_duration = 5.0;
  s.gripper_timing.latency = 0.05;
  s.gripper_timing.speed = 0.1;
  return s;
}

Eigen::VectorXd vec2(double a, double b) {
  Eigen::VectorXd v(2);
  v << a, b;
  return v;
}

}  // namespace

TEST(TrackingVelocity, TheTrajectorysVelocityPlusABoundedPull) {
  const Eigen::VectorXd v = trackingVelocity(vec2(0.01, 1.0), vec2(0.3, -0.1), vec2(0.0, 0.0));
  EXPECT_NEAR(v[0], 0.3 + kTrackingGain * 0.01, 1e-12);   // within the clamp: the gain
  EXPECT_NEAR(v[1], -0.1 + kMaxTrackingPull, 1e-12);      // far off: the clamp
}

TEST(ArmMotions, MoveToArrivesInPositionModeAndHoldsThere) {
  FakeArm arm;
  ArmMotions motions(arm, settings());
  motions.moveTo(vec2(0.5, -0.3), {0.6, 0.6}, 1.5, "the start pose");
  EXPECT_NEAR(arm.q[0], 0.5, 1e-12);
  EXPECT_NEAR(arm.q[1], -0.3, 1e-12);
  EXPECT_FALSE(arm.velocity_mode);
  // Streamed waypoints at position_rate for the move's duration (a cosine or ramped profile of
  // 0.5 rad at 0.6 rad/s and 1.5 rad/s^2 takes more than a second), never one far target.
  EXPECT_GT(arm.position_commands, 100);
}

TEST(ArmMotions, FollowInVelocityModeTracksTheMove) {
  FakeArm arm;
  ArmMotionSettings s = settings();
  s.velocity_mode = true;
  ArmMotions motions(arm, s);
  motions.moveTo(vec2(0.4, 0.2), {0.6, 0.6}, 1.5, "the target pose");
  EXPECT_GT(arm.velocity_commands, 50);
  EXPECT_NEAR(arm.q[0], 0.4, 1e-9);  // the final position hold
}

TEST(ArmMotions, AMoveThatNeverArrivesAbortsNamingIt) {
  FakeArm arm;
  ArmMotionSettings s = settings();
  s.max_duration = 0.5;
  ArmMotions motions(arm, s);
  const JointMove move({0.0, 0.0}, {0.1, 0.0}, 0.6, 1.5);
  try {
    // The move ends at 0.1 rad; `to` (where it must settle) is 5 rad away: it never arrives.
    motions.follow(move, move.duration(), vec2(5.0, 0.0), false, "the far pose");
    FAIL() << "no abort";
  } catch (const SessionAborted& e) {
    EXPECT_NE(e.message.find("did not reach the far pose within 0.5 s"), std::string::npos) << e.message;
  }
  EXPECT_LT(arm.t, 0.6);
}

TEST(ArmMotions, ACancelEndsAHoldWithinACycle) {
  FakeArm arm;
  arm.cancel_after_checks = 3;
  ArmMotions motions(arm, settings());
  EXPECT_THROW(motions.holdFor(vec2(0.0, 0.0), 10.0), SessionCancelled);
  EXPECT_LT(arm.t, 0.05);
}

TEST(ArmMotions, HoldForResendsThePositionAt20HzAndLastsItsTime) {
  FakeArm arm;
  ArmMotions motions(arm, settings());
  motions.holdFor(vec2(0.1, 0.2), 1.0);
  EXPECT_NEAR(arm.t, 1.0, 1e-9);
  EXPECT_EQ(arm.position_commands, 20);
}

TEST(ArmMotions, GripWaitsForTheFingersTravel) {
  FakeArm arm;
  arm.finger = 0.0179;
  ArmMotionSettings s = settings();
  s.grip_percent = 0.0;  // 16 mm
  ArmMotions motions(arm, s);
  motions.grip();
  ASSERT_EQ(arm.go.size(), 1u);
  EXPECT_EQ(arm.go[0], 0.0);
  EXPECT_NEAR(arm.t, 0.05 + (0.0179 - 0.016) / 0.1 + 0.05, 1e-9);  // latency, travel, margin
}

TEST(CommandCycle, KeepsItsPeriodAndRestartsAfterAStallInsteadOfBursting) {
  FakeArm arm;
  arm.stall_at = 0.05;
  arm.stall = 0.2;  // a stalled loop
  CommandCycle cycle(arm, 0.01);
  for (int i = 0; i < 20; ++i) cycle.sleep();
  // 10 ms apart before the stall and after it; as ros::Rate, the cycle right after the overrun
  // starts at once, and the 20 it missed are not fired in a burst.
  int immediate = 0;
  for (std::size_t i = 1; i < arm.sleeps.size(); ++i) {
    const double gap = arm.sleeps[i] - arm.sleeps[i - 1];
    if (gap < 0.0099) ++immediate;
    else EXPECT_NEAR(gap, arm.sleeps[i] > 0.06 && arm.sleeps[i - 1] < 0.06 ? 0.2 : 0.01, 1e-9) << i;
  }
  EXPECT_EQ(immediate, 1);
  EXPECT_NEAR(arm.sleeps.back(), 0.25 + 13 * 0.01, 1e-9);  // 5 cycles, the stalled one, the immediate one, 13 more
}
