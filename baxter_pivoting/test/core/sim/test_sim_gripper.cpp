// The simulated gripper: protocol, calibration, latency, finger motion and error (sim/sim_gripper.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

#include "baxter_pivoting/sim/sim_gripper.h"

using namespace baxter_pivoting;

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

TEST(SimGripper, FingerOffsetShiftsEveryCommandedDistance) {
  auto cfg = quietGripper();
  cfg.start_calibrated = true;
  cfg.latency = 0.0;
  cfg.finger_offset = 0.0003;
  cfg.object_width = 0.0189;
  SimGripper g(cfg);
  g.step(0.0, true);
  EXPECT_NEAR(g.fingerDistance(), 0.016 + 0.0003, 1e-12) << "at the start position too";
  double t = 0.0;
  for (const double p : {5.0, 2.6, 6.5, 0.0}) {
    ASSERT_EQ(g.handle(65538, "go", "{\"position\": " + std::to_string(p) + "}", t).status,
              GripperCommandStatus::kAccepted);
    run(g, t, t + 0.2);
    t += 0.2;
    ASSERT_DOUBLE_EQ(g.position(), p) << "the reported position is the command";
    EXPECT_NEAR(g.nominalDistance(), 0.016 + p * 0.0004167, 1e-12);
    EXPECT_NEAR(g.fingerDistance(), g.nominalDistance() + 0.0003, 1e-12) << "at " << p << " %";
  }
  // A stop mid-move keeps the offset (and does not count it twice).
  ASSERT_EQ(g.handle(65538, "go", "{\"position\": 50}", t).status, GripperCommandStatus::kAccepted);
  run(g, t, t + 0.1);
  ASSERT_EQ(g.handle(65538, "stop", "", t + 0.1).status, GripperCommandStatus::kAccepted);
  EXPECT_NEAR(g.fingerDistance(), g.nominalDistance() + 0.0003, 1e-12);

  // Where it grips moves with the offset: at 6.5 % the nominal 18.71 mm squeezes the 18.9 mm tool,
  // the true 19.01 mm does not.
  cfg.start_position = 6.5;
  EXPECT_FALSE(SimGripper(cfg).gripping());
  cfg.finger_offset = 0.0;
  EXPECT_TRUE(SimGripper(cfg).gripping());
  cfg.finger_offset = NAN;
  EXPECT_THROW(SimGripper{cfg}, std::invalid_argument);
}

TEST(SimGripper, FingerOffsetAddsToThePerGoError) {
  auto cfg = quietGripper();
  cfg.finger_sigma = 0.0005;
  cfg.start_calibrated = true;
  cfg.latency = 0.0;
  cfg.max_speed = 1e6;
  SimGripper plain(cfg);
  cfg.finger_offset = -0.0002;
  SimGripper offset(cfg);  // same seed: the same draws
  plain.step(0.0, true);
  offset.step(0.0, true);
  double t = 0.0;
  for (int k = 0; k < 20; ++k) {
    const std::string args = "{\"position\": " + std::to_string(k % 2 ? 5.0 : 6.0) + "}";
    ASSERT_EQ(plain.handle(65538, "go", args, t).status, GripperCommandStatus::kAccepted);
    ASSERT_EQ(offset.handle(65538, "go", args, t).status, GripperCommandStatus::kAccepted);
    t += 1e-3;
    plain.step(t, true);
    offset.step(t, true);
    EXPECT_NEAR(offset.fingerDistance(), plain.fingerDistance() - 0.0002, 1e-12);
  }
}

// ---- what Baxter's SDK relies on (baxter_interface 1.2 re-sends a blocking command at 100 Hz) ----
namespace {
GripperCommand sdk(const std::string& command, const std::string& args, std::uint32_t sequence) {
  GripperCommand c;
  c.id = 65538;
  c.command = command;
  c.args = args;
  c.sender = "/sdk_client_" + command;
  c.sequence = sequence;
  return c;
}
// Steps at 1 kHz from t0 to t1, re-sending `cmd` every 10 ms as Gripper.command(block=True) does.
void runResending(SimGripper& g, const GripperCommand& cmd, double t0, double t1) {
  int k = 0;
  for (double t = t0; t <= t1 + 1e-9; t += 1e-3, ++k) {
    if (k % 10 == 0) EXPECT_EQ(g.handle(cmd, t).status, GripperCommandStatus::kAccepted);
    g.step(t, true);
  }
}
}  // namespace

TEST(SimGripper, RepeatedCalibrateDoesNotRestart) {
  SimGripper g(quietGripper());  // calibration 0.5 s
  g.step(0.0, true);
  const GripperCommand cal = sdk("calibrate", "", 7);
  ASSERT_EQ(g.handle(cal, 0.0).status, GripperCommandStatus::kAccepted);
  EXPECT_TRUE(g.handle(cal, 0.01).repeat);
  runResending(g, cal, 0.0, 0.51);
  EXPECT_TRUE(g.calibrated()) << "100 Hz copies restarted the calibration";
  EXPECT_TRUE(g.ready());
  EXPECT_EQ(g.lastSender(), "/sdk_client_calibrate");
  EXPECT_EQ(g.lastSequence(), 7u);
  EXPECT_EQ(g.lastCommand(), "calibrate");
  // A new sequence is a new calibrate: it starts over.
  ASSERT_FALSE(g.handle(sdk("calibrate", "", 8), 0.52).repeat);
  EXPECT_FALSE(g.calibrated());
}

TEST(SimGripper, RepeatedGoKeepsMovingAfterOneLatency) {
  auto cfg = quietGripper();
  cfg.start_calibrated = true;
  SimGripper g(cfg);  // 100 %/s at velocity 50, latency 0.05 s
  g.step(0.0, true);
  const GripperCommand go = sdk("go", "{\"position\": 50.0}", 3);
  // 0.05 s latency + 0.5 s of travel: there by 0.56 s although copies arrive every 10 ms.
  runResending(g, go, 0.0, 0.56);
  EXPECT_DOUBLE_EQ(g.position(), 50.0);
  EXPECT_FALSE(g.moving());
}

TEST(SimGripper, SameSequenceWithOtherArgsIsANewCommand) {
  auto cfg = quietGripper();
  cfg.start_calibrated = true;
  SimGripper g(cfg);
  g.step(0.0, true);
  ASSERT_EQ(g.handle(sdk("go", "{\"position\": 50.0}", 3), 0.0).status, GripperCommandStatus::kAccepted);
  const auto r = g.handle(sdk("go", "{\"position\": 20.0}", 3), 0.01);
  EXPECT_FALSE(r.repeat);
  EXPECT_DOUBLE_EQ(g.target(), 20.0);
  // Without sender and sequence nothing is taken for a copy: each calibrate restarts.
  ASSERT_EQ(g.handle(65538, "calibrate", "", 0.02).status, GripperCommandStatus::kAccepted);
  EXPECT_FALSE(g.handle(65538, "calibrate", "", 0.03).repeat);
}

TEST(SimGripper, AnOpeningGoClearsGrippingAtOnce) {
  auto cfg = quietGripper();
  cfg.start_calibrated = true;
  cfg.start_position = 0.0;  // 16 mm: squeezing the 18.9 mm tool
  SimGripper g(cfg);
  g.step(0.0, true);
  ASSERT_TRUE(g.gripping());
  ASSERT_EQ(g.handle(sdk("go", "{\"position\": 100.0}", 1), 0.0).status, GripperCommandStatus::kAccepted);
  EXPECT_FALSE(g.gripping()) << "still inside the latency, the fingers have not moved, yet it is opening";
  EXPECT_DOUBLE_EQ(g.position(), 0.0);
  // Closing again onto the tool grips once the fingers are narrower than it.
  run(g, 0.0, 1.2);
  ASSERT_DOUBLE_EQ(g.position(), 100.0);
  ASSERT_EQ(g.handle(sdk("go", "{\"position\": 0.0}", 2), 1.2).status, GripperCommandStatus::kAccepted);
  EXPECT_FALSE(g.gripping());
  run(g, 1.2, 2.4);
  EXPECT_TRUE(g.gripping());
}

// The SDK's gripper action server re-sends go every 50 ms, each with a new sequence: on the robot a
// new command updates a moving gripper, so the fingers arrive after one latency plus the travel.
TEST(SimGripper, NewSequencesEvery50MsDoNotRestartTheLatency) {
  auto cfg = quietGripper();
  cfg.start_calibrated = true;
  SimGripper g(cfg);  // 100 %/s at velocity 50, latency 0.05 s
  g.step(0.0, true);
  std::uint32_t sequence = 1;
  int k = 0;
  for (double t = 0.0; t <= 1.06 + 1e-9; t += 1e-3, ++k) {
    if (k % 50 == 0) ASSERT_EQ(g.handle(sdk("go", "{\"position\": 100.0}", sequence++), t).status,
                               GripperCommandStatus::kAccepted);
    g.step(t, true);
  }
  EXPECT_DOUBLE_EQ(g.position(), 100.0) << "0.05 s latency + 1.0 s of travel";
  EXPECT_FALSE(g.moving());
}

TEST(SimGripper, ANewTargetWhileMovingContinuesWithoutLatency) {
  auto cfg = quietGripper();
  cfg.start_calibrated = true;
  SimGripper g(cfg);
  g.step(0.0, true);
  ASSERT_EQ(g.handle(sdk("go", "{\"position\": 100.0}", 1), 0.0).status, GripperCommandStatus::kAccepted);
  run(g, 0.0, 0.25);  // 0.05 s latency, then 0.2 s at 100 %/s
  ASSERT_NEAR(g.position(), 20.0, 0.2);
  // Back towards 0: it turns at once, no second latency.
  ASSERT_EQ(g.handle(sdk("go", "{\"position\": 0.0}", 2), 0.25).status, GripperCommandStatus::kAccepted);
  run(g, 0.25, 0.35);
  EXPECT_NEAR(g.position(), 10.0, 0.2);
  run(g, 0.35, 0.46);
  EXPECT_DOUBLE_EQ(g.position(), 0.0);
  // From rest, the latency applies again.
  ASSERT_EQ(g.handle(sdk("go", "{\"position\": 50.0}", 3), 1.0).status, GripperCommandStatus::kAccepted);
  run(g, 1.0, 1.04);
  EXPECT_DOUBLE_EQ(g.position(), 0.0) << "inside the latency from rest";
  run(g, 1.04, 1.15);
  EXPECT_NEAR(g.position(), 10.0, 0.2);
}

TEST(SimGripper, AGoWhileWaitingOutTheLatencyKeepsItsStart) {
  auto cfg = quietGripper();
  cfg.start_calibrated = true;
  SimGripper g(cfg);
  g.step(0.0, true);
  ASSERT_EQ(g.handle(sdk("go", "{\"position\": 100.0}", 1), 0.0).status, GripperCommandStatus::kAccepted);
  run(g, 0.0, 0.03);
  ASSERT_EQ(g.handle(sdk("go", "{\"position\": 80.0}", 2), 0.03).status, GripperCommandStatus::kAccepted);
  run(g, 0.03, 0.15);  // moving since 0.05 s, not since 0.08 s
  EXPECT_NEAR(g.position(), 10.0, 0.2);
}

// ---- the pads' force (EndEffectorState.force) ------------------------------------------------------
namespace {
// Calibrated, at `percent` after the move.
void goTo(SimGripper& g, double percent, double& t) {
  ASSERT_EQ(g.handle(65538, "go", "{\"position\": " + std::to_string(percent) + "}", t).status,
            GripperCommandStatus::kAccepted);
  run(g, t, t + 1.5);
  t += 1.5 + 1e-3;
  ASSERT_DOUBLE_EQ(g.position(), percent);
}
}  // namespace

TEST(SimGripper, PadForceIsZeroAboveTheToolAndTheSqueezeBelowIt) {
  SimGripperConfig c = quietGripper();
  c.start_calibrated = true;
  c.object_width = 0.0189;  // d0
  c.pad_stiffness = 10000.0;
  c.full_scale_force = 35.0;
  SimGripper g(c);
  double t = 0.0;
  g.step(t, true);
  // 0 %: 16 mm, 2.9 mm of squeeze: 29 N, 82.9 % of 35 N.
  EXPECT_NEAR(g.padForce(), 29.0, 1e-9);
  EXPECT_NEAR(gripForcePercent(g.padForce(), c.full_scale_force), 100.0 * 29.0 / 35.0, 1e-9);
  // Wider than the tool (d0 at 6.96 %): nothing to press on.
  for (double p : {100.0, 20.0, 7.0}) {
    goTo(g, p, t);
    EXPECT_DOUBLE_EQ(g.padForce(), 0.0) << p << " %";
  }
  // Narrower: k (d0 - d), linear in the squeeze.
  for (double p : {6.9, 5.0, 2.0}) {
    goTo(g, p, t);
    const double d = 0.016 + p * 0.0004167;
    EXPECT_NEAR(g.padForce(), 10000.0 * (0.0189 - d), 1e-9) << p << " %";
    EXPECT_GT(g.padForce(), 0.0);
  }
}

TEST(SimGripper, PadForceFeelsTheTrueSeparationNotTheReportedPosition) {
  // A finger offset moves where the force rises; the reported position does not show it.
  SimGripperConfig c = quietGripper();
  c.start_calibrated = true;
  c.finger_offset = 0.0005;
  SimGripper g(c);
  g.step(0.0, true);
  EXPECT_DOUBLE_EQ(g.position(), 0.0);
  EXPECT_NEAR(g.padForce(), 10000.0 * (0.0189 - 0.0165), 1e-9);
}

TEST(SimGripper, ForcePercentSaturatesAtFullScale) {
  SimGripperConfig c = quietGripper();
  c.start_calibrated = true;
  c.pad_stiffness = 20000.0;  // 58 N at the closed grip, beyond 35 N
  SimGripper g(c);
  g.step(0.0, true);
  EXPECT_NEAR(g.padForce(), 58.0, 1e-9);
  EXPECT_DOUBLE_EQ(gripForcePercent(g.padForce(), 35.0), 100.0);
  EXPECT_DOUBLE_EQ(gripForcePercent(0.0, 35.0), 0.0);
  EXPECT_DOUBLE_EQ(gripForcePercent(-1.0, 35.0), 0.0);
  EXPECT_DOUBLE_EQ(gripForcePercent(17.5, 35.0), 50.0);
  SimGripperConfig bad = quietGripper();
  bad.pad_stiffness = 0.0;
  EXPECT_THROW(SimGripper{bad}, std::invalid_argument);
  bad = quietGripper();
  bad.full_scale_force = NAN;
  EXPECT_THROW(SimGripper{bad}, std::invalid_argument);
}
