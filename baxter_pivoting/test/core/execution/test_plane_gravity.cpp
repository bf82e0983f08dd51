// Unit tests for the in-plane gravity from the pivot frame (plane_gravity.h).
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/execution/plane_gravity.h"

using namespace baxter_pivoting;

TEST(PlaneGravityFromPivotFrame, MatchesTheDynamicsCoreAndLevelsSmallTilts) {
  const auto g = planeGravityFromPivotFrame(1.7, 0.0, 0.05);
  const auto ref = InPlaneGravity::fromPivotFrame(1.7, 0.0);
  EXPECT_DOUBLE_EQ(g.g_p, ref.g_p);
  EXPECT_DOUBLE_EQ(g.direction, ref.direction);
  EXPECT_NEAR(g.g_p, -1.7, 1e-12);
  const auto tilted = planeGravityFromPivotFrame(0.0, -2.0, 0.05);
  EXPECT_NEAR(tilted.direction, -M_PI / 2, 1e-12);
  // The torque the core computes from it: m r g_p sin(theta - direction) = m r (g_y cos - g_x sin).
  PivotModel<double> m;
  m.gravity = {tilted.g_p, tilted.direction};
  const double theta = 0.3;
  EXPECT_NEAR(m.gravityTorque(theta), m.tool.mass * m.tool.radius * (-2.0 * std::cos(theta)), 1e-12);
  const auto level = planeGravityFromPivotFrame(0.03, 0.02, 0.05);
  EXPECT_DOUBLE_EQ(level.g_p, 0.0);
  EXPECT_THROW(planeGravityFromPivotFrame(NAN, 0.0, 0.05), std::invalid_argument);
}
