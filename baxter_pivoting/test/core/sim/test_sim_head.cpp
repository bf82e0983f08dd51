// The simulated head: pan at the commanded speed within the limits, the nod's span, the enable
// rule and bad commands (sim/sim_head.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "baxter_pivoting/sim/sim_head.h"

using namespace baxter_pivoting;

namespace {
// Steps the head from t0 to t1 at 1 kHz.
void run(SimHead& h, double t0, double t1, bool enabled = true) {
  for (double t = t0 + 1e-3; t <= t1 + 1e-9; t += 1e-3) h.step(1e-3, t, enabled);
}
}  // namespace

TEST(SimHead, PansToTheTargetAtTheCommandedSpeed) {
  SimHead h(SimHeadConfig{});  // 2 rad/s at ratio 1, 8 rad/s^2
  ASSERT_EQ(h.commandPan(1.0, 0.5, kPanEnable), "");
  EXPECT_TRUE(h.turning());
  run(h, 0.0, 0.5);
  // 1 rad/s top speed, reached after 0.125 s: ~0.44 rad by 0.5 s.
  EXPECT_NEAR(h.pan(), 0.5 * 1.0 * 0.125 + 1.0 * (0.5 - 0.125), 0.01);
  EXPECT_NEAR(h.panVelocity(), 1.0, 1e-9);
  run(h, 0.5, 2.0);
  EXPECT_DOUBLE_EQ(h.pan(), 1.0);
  EXPECT_FALSE(h.turning());
}

TEST(SimHead, ATargetBeyondTheRangeStopsAtTheLimit) {
  SimHead h(SimHeadConfig{});
  ASSERT_EQ(h.commandPan(-1.5, 1.0, kPanVoid), "");
  run(h, 0.0, 3.0);
  EXPECT_DOUBLE_EQ(h.pan(), -1.3963);
  EXPECT_FALSE(h.turning());
}

TEST(SimHead, DisabledItHoldsAndForgetsTheTarget) {
  SimHead h(SimHeadConfig{});
  ASSERT_EQ(h.commandPan(1.0, 1.0, kPanEnable), "");
  run(h, 0.0, 1.0, false);
  EXPECT_DOUBLE_EQ(h.pan(), 0.0);
  run(h, 1.0, 2.0, true);
  EXPECT_DOUBLE_EQ(h.pan(), 0.0) << "no lunge to an old target after enabling";
}

TEST(SimHead, PanDisabledByRequestHolds) {
  SimHead h(SimHeadConfig{});
  ASSERT_EQ(h.commandPan(1.0, 1.0, kPanDisable), "");
  EXPECT_FALSE(h.panEnabled());
  run(h, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(h.pan(), 0.0);
  EXPECT_FALSE(h.turning());
  ASSERT_EQ(h.commandPan(1.0, 1.0, kPanEnable), "");
  run(h, 1.0, 3.0);
  EXPECT_DOUBLE_EQ(h.pan(), 1.0);
}

TEST(SimHead, BadCommandsChangeNothing) {
  SimHead h(SimHeadConfig{});
  EXPECT_NE(h.commandPan(std::numeric_limits<double>::quiet_NaN(), 1.0, kPanEnable), "");
  EXPECT_NE(h.commandPan(0.5, 1.5, kPanEnable), "");
  EXPECT_NE(h.commandPan(0.5, -0.1, kPanEnable), "");
  EXPECT_NE(h.commandPan(0.5, 1.0, 3), "");
  run(h, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(h.pan(), 0.0);
  EXPECT_TRUE(h.panEnabled());
  EXPECT_DOUBLE_EQ(h.target(), 0.0);
}

TEST(SimHead, ZeroSpeedRatioLeavesTheHeadStill) {
  SimHead h(SimHeadConfig{});
  ASSERT_EQ(h.commandPan(1.0, 0.0, kPanEnable), "");
  run(h, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(h.pan(), 0.0);
  EXPECT_FALSE(h.turning());
}

TEST(SimHead, ANodLastsItsDurationAndResendsDoNotRestartIt) {
  SimHeadConfig c;
  c.nod_duration = 0.5;
  SimHead h(c);
  EXPECT_FALSE(h.nodding());
  h.commandNod(true, 0.0);
  run(h, 0.0, 0.01);
  EXPECT_TRUE(h.nodding());
  // The SDK re-sends true until it sees the nod, then false until it ends.
  for (double t = 0.01; t < 0.4; t += 0.01) {
    h.commandNod(true, t);
    run(h, t, t + 0.01);
  }
  h.commandNod(false, 0.4);
  run(h, 0.4, 0.45);
  EXPECT_TRUE(h.nodding());
  run(h, 0.45, 0.53);
  EXPECT_FALSE(h.nodding()) << "re-sent nods restarted it";
  h.commandNod(false, 0.6);
  run(h, 0.6, 0.7);
  EXPECT_FALSE(h.nodding()) << "false starts nothing";
}

TEST(SimHead, BadConfigurationThrows) {
  SimHeadConfig c;
  c.max_velocity = 0.0;
  EXPECT_THROW(SimHead{c}, std::invalid_argument);
  c = SimHeadConfig{};
  c.lower = 1.0;
  c.upper = -1.0;
  EXPECT_THROW(SimHead{c}, std::invalid_argument);
  c = SimHeadConfig{};
  c.start_pan = 2.0;
  EXPECT_THROW(SimHead{c}, std::invalid_argument);
}
