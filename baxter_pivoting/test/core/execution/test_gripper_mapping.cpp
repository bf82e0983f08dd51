// Unit tests for the gripper's metres <-> percent mapping (gripper_mapping.h).
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/execution/gripper_mapping.h"

using namespace baxter_pivoting;

TEST(GripperMapping, RoundTripsAndClips) {
  GripperMapping m{0.016, 0.057666};
  EXPECT_NO_THROW(m.validate());
  EXPECT_NEAR(m.percentFromDistance(0.016), 0.0, 1e-12);
  EXPECT_NEAR(m.percentFromDistance(0.057666), 100.0, 1e-9);
  EXPECT_NEAR(m.distanceFromPercent(m.percentFromDistance(0.0187)), 0.0187, 1e-12);
  EXPECT_DOUBLE_EQ(m.percentFromDistance(0.001), 0.0);
  EXPECT_DOUBLE_EQ(m.percentFromDistance(0.2), 100.0);
  EXPECT_THROW(m.percentFromDistance(NAN), std::invalid_argument);
  GripperMapping bad{0.05, 0.01};
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}
