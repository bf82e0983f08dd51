// Unit tests for stage 1's timing in a late-running command loop (stage1_timing.h): the clock's
// bounded catch-up, the stop at the planned travel, and the fingers' lead time.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "baxter_pivoting/execution/stage1_timing.h"

using namespace baxter_pivoting;

namespace {
constexpr double kPeriod = 1.0 / 800.0;
// As the executor: 1.5 command periods, but at least 4 ms (a steadily slow loop follows time).
constexpr double kAllowance = 0.004;
constexpr double kHold = 0.2;  // Baxter's command timeout

// The ramp's largest scale step in one allowance (the cosine's peak rate, pi / (2 T)).
double nominalStep(const Stage1Profile& p) { return M_PI / (2.0 * p.ramp_time) * kAllowance; }

struct LoopRun {
  double travel = 0.0;        // s at full speed the held commands moved the arm
  double largest_step = 0.0;  // largest rise of the commanded scale between commands
  double stop = 0.0;          // s: the stop command
  double release = NAN;       // s: the fingers' command
  double scale_at_stop = 0.0; // of the full velocity, the last command before the stop
};

// A loop at kPeriod whose cycles stall for stall(i) s before cycle i; the arm holds each command.
LoopRun run(Stage1Timing& timing, const std::function<double(int)>& stall) {
  LoopRun out;
  double now = 0.0, commanded = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double gap = i == 0 ? 0.0 : kPeriod + stall(i);
    out.travel += commanded * std::min(gap, kHold);
    now += gap;
    const Stage1Timing::Cycle c = timing.advance(now);
    if (c.release) out.release = now;
    if (c.stop) {
      out.stop = now;
      out.scale_at_stop = commanded;
      return out;
    }
    out.largest_step = std::max(out.largest_step, c.scale - commanded);
    commanded = c.scale;
  }
  ADD_FAILURE() << "stage 1 never stopped";
  return out;
}

// Stalls of `length` s every `every` cycles (a loaded machine).
std::function<double(int)> stallsOf(double length, int every) {
  return [=](int i) { return i % every == 0 ? length : 0.0; };
}
}  // namespace

TEST(Stage1Clock, FollowsTimeWhenOnTimeAndNeverRunsAhead) {
  const Stage1Profile p{0.2, 0.05};
  EXPECT_DOUBLE_EQ(advanceStage1Clock(p, 0.1, 0.1 + 0.9 * kAllowance, kAllowance), 0.1 + 0.9 * kAllowance);
  EXPECT_DOUBLE_EQ(advanceStage1Clock(p, 0.1, 0.09, kAllowance), 0.1);
  EXPECT_THROW(advanceStage1Clock(p, 0.1, NAN, kAllowance), std::invalid_argument);
  EXPECT_THROW(advanceStage1Clock(p, 0.1, 0.2, 0.0), std::invalid_argument);
}

TEST(Stage1Clock, CatchesUpOnlyAsFastAsTheRampsSteepestStep) {
  const Stage1Profile p{0.2, 0.05};
  // 50 ms late at mid-ramp, where the ramp is steepest: one allowance, hardly more.
  const double mid = advanceStage1Clock(p, 0.1, 0.15, kAllowance);
  EXPECT_NEAR(mid, 0.1 + kAllowance, 1e-5);
  // Near the ramp's start its slope is gentle: more of the lag goes, for the same velocity step.
  const double early = advanceStage1Clock(p, 0.005, 0.055, kAllowance);
  EXPECT_GT(early - 0.005, 3.0 * kAllowance);
  EXPECT_NEAR(p.scaleAt(early) - p.scaleAt(0.005), nominalStep(p), 1e-9);
  // In the cruise nothing changes: the whole lag at once.
  EXPECT_DOUBLE_EQ(advanceStage1Clock(p, 0.199, 0.26, kAllowance), 0.26);
}

TEST(Stage1Clock, TravelIsTheIntegralOfTheScale) {
  const Stage1Profile p{0.2, 0.05};
  double sum = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) sum += p.scaleAt((i + 0.5) * p.stopTime() / n) * p.stopTime() / n;
  EXPECT_NEAR(p.travelAt(p.stopTime()), sum, 1e-9);
  EXPECT_NEAR(p.travelAt(p.stopTime()), 0.5 * 0.2 + 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(p.travelAt(-1.0), 0.0);
}

TEST(Stage1Timing, OnTimeItIsTheProfile) {
  const Stage1Profile p{0.25, 0.05};
  Stage1Timing timing(p, -0.03, kAllowance, kHold);
  const LoopRun r = run(timing, [](int) { return 0.0; });
  EXPECT_NEAR(r.stop, p.stopTime(), 1.5 * kPeriod);
  EXPECT_NEAR(r.release, p.stopTime() - 0.03, 1.5 * kPeriod);
  EXPECT_NEAR(r.travel, timing.plannedTravel(), kPeriod);
  EXPECT_DOUBLE_EQ(r.scale_at_stop, 1.0);
  EXPECT_EQ(timing.lateCycles(), 0);
  EXPECT_NEAR(timing.cruiseStart(), p.ramp_time, 1.5 * kPeriod);
}

TEST(Stage1Timing, AStallingLoopNeitherJoltsNorOverrunsThePlannedTravel) {
  const Stage1Profile p{0.25, 0.05};
  // A steadily slow loop (3-4 ms gaps), late cycles of 8 ms, stalls of 30 ms: as seen on loaded
  // machines.
  struct Case {
    double stall;
    int every;
  };
  for (const Case k : {Case{0.002, 1}, Case{0.0025, 1}, Case{0.008, 10}, Case{0.008, 40}, Case{0.03, 40}}) {
    Stage1Timing timing(p, -0.03, kAllowance, kHold);
    const LoopRun r = run(timing, stallsOf(k.stall, k.every));
    SCOPED_TRACE(testing::Message() << "stall " << k.stall << " s every " << k.every << " cycles");
    // The velocity never steps more than the ramp's own steepest step.
    EXPECT_LE(r.largest_step, nominalStep(p) + 1e-9);
    // The stop comes from the full velocity.
    EXPECT_DOUBLE_EQ(r.scale_at_stop, 1.0);
    // The travel is what was planned, within one stall of the cruise (the fingers' lead time
    // is kept once their command went out; the stop never comes before it).
    EXPECT_NEAR(r.travel, timing.plannedTravel(), k.stall + kPeriod);
    // (to the nearest cycle)
    EXPECT_GE(r.stop - r.release, 0.03 - 0.5 * (kPeriod + k.stall) - 1e-9);
    if (kPeriod + k.stall > kAllowance) {
      EXPECT_GT(timing.lateCycles(), 0);
    }
  }
}

TEST(Stage1Timing, AMostlyStalledLoopStillNeverJolts) {
  // A loop stalled most of the time (8 ms after every other cycle, 30 ms every 10): the ramp must
  // stretch or jolt, and it stretches; the stop still comes from the full velocity, and the
  // travel is less than a clock that never catches up gives.
  const Stage1Profile p{0.25, 0.05};
  for (const auto& stalls : {stallsOf(0.008, 2), stallsOf(0.03, 10)}) {
    Stage1Timing timing(p, -0.03, kAllowance, kHold);
    const LoopRun r = run(timing, stalls);
    Stage1Timing stretched(p, -0.03, kAllowance, kHold, 1e9);
    const LoopRun s = run(stretched, stalls);
    EXPECT_LE(r.largest_step, nominalStep(p) + 1e-9);
    EXPECT_DOUBLE_EQ(r.scale_at_stop, 1.0);
    EXPECT_LE(r.travel, s.travel + 1e-9);
  }
}

TEST(Stage1Timing, ALongStretchedRampShortensTheCruise) {
  // Stalls at mid-ramp only, where the clock cannot catch up: the ramp stretches and travels
  // farther, and the cruise gives that back, so the stop lands at the planned travel.
  const Stage1Profile p{0.25, 0.1};
  Stage1Timing timing(p, -0.01, kAllowance, kHold);
  const int mid_from = static_cast<int>(0.08 / kPeriod), mid_to = static_cast<int>(0.15 / kPeriod);
  const LoopRun r = run(timing, [&](int i) { return i > mid_from && i < mid_to && i % 4 == 0 ? 0.006 : 0.0; });
  EXPECT_GT(timing.lateCycles(), 10);
  EXPECT_NEAR(r.travel, timing.plannedTravel(), 2.0 * kPeriod);
  EXPECT_DOUBLE_EQ(r.scale_at_stop, 1.0);
  // A clock that only stretches would have stopped on its own clock, farther.
  Stage1Timing stretched(p, -0.01, kAllowance, kHold, 1e9);
  const LoopRun s = run(stretched, [&](int i) { return i > mid_from && i < mid_to && i % 4 == 0 ? 0.006 : 0.0; });
  EXPECT_NEAR(s.travel, timing.plannedTravel(), 2.0 * kPeriod);  // the stop still at the travel
  EXPECT_GT(s.stop, r.stop);  // but later: it never caught up where it could
}

TEST(Stage1Timing, ALateReleaseKeepsTheFingersLeadTime) {
  // A stall just before the release is due: the command goes out late, and the stop waits the
  // whole lead time after it (the fingers must reach d* at the stop), travelling a little farther.
  const Stage1Profile p{0.2, 0.05};
  Stage1Timing timing(p, -0.04, kAllowance, kHold);
  const int before_release = static_cast<int>((p.stopTime() - 0.045) / kPeriod);
  const LoopRun r = run(timing, [&](int i) { return i == before_release ? 0.02 : 0.0; });
  EXPECT_NEAR(r.stop - r.release, 0.04, 1.5 * kPeriod);
  EXPECT_GT(r.travel, timing.plannedTravel() + 0.005);
  EXPECT_LT(r.travel, timing.plannedTravel() + 0.02 + kPeriod);
}

TEST(Stage1Timing, RefusesBadInput) {
  const Stage1Profile p{0.2, 0.05};
  EXPECT_THROW(Stage1Timing(p, NAN, kAllowance, kHold), std::invalid_argument);
  EXPECT_THROW(Stage1Timing(p, -0.01, 0.0, kHold), std::invalid_argument);
  EXPECT_THROW(Stage1Timing(p, -0.01, kAllowance, -1.0), std::invalid_argument);
  EXPECT_THROW(Stage1Timing(Stage1Profile{-0.1, 0.05}, -0.01, kAllowance, kHold), std::invalid_argument);
  Stage1Timing t(p, -0.01, kAllowance, kHold);
  t.advance(0.1);
  EXPECT_THROW(t.advance(0.05), std::invalid_argument);
  EXPECT_THROW(t.advance(NAN), std::invalid_argument);
}
