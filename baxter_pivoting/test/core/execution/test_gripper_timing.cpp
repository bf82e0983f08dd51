// Unit tests for the release and re-grip timing (gripper_timing.h).
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/execution/gripper_timing.h"

using namespace baxter_pivoting;

TEST(ReleaseTiming, FingersReachTheTargetAtTheSyncPoint) {
  GripperTiming g{0.05, 0.1};
  // From 16.5 mm to 18.7 mm: 2.2 mm at 0.1 m/s = 22 ms, plus 50 ms latency.
  const double t = releaseCommandTime(g, 0.0165, 0.0187, 0.0);
  EXPECT_NEAR(t, -(0.05 + 0.022), 1e-12);
  // The command time plus the travel lands on the sync point, for any offset.
  for (double offset : {-0.02, 0.0, 0.03}) {
    const double cmd = releaseCommandTime(g, 0.0165, 0.0187, offset);
    EXPECT_NEAR(cmd + g.travelTime(0.0165, 0.0187), offset, 1e-12);
  }
  EXPECT_THROW(releaseCommandTime(GripperTiming{0.05, 0.0}, 0.0165, 0.0187, 0.0), std::invalid_argument);
  EXPECT_THROW(releaseCommandTime(g, NAN, 0.0187, 0.0), std::invalid_argument);
}

TEST(RegripTiming, FingersCloseAtThePredictedStop) {
  GripperTiming g{0.05, 0.1};
  const double cmd = regripCommandTime(g, 0.0187, 0.0165, 0.04, 0.2);
  EXPECT_NEAR(cmd + g.travelTime(0.0187, 0.0165), 0.04 + 0.2, 1e-12);
  EXPECT_THROW(regripCommandTime(g, 0.0187, 0.0165, 0.04, -1.0), std::invalid_argument);
}
