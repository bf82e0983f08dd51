// The pivot's geometry for rviz: the tool's outline turns with theta, the goal sector spans exactly
// its bounds, the friction text carries one standard deviation (viz/pivot_scene.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "baxter_pivoting/viz/pivot_scene.h"

using namespace baxter_pivoting;

TEST(PivotScene, ToolOutlineLiesAlongTheAngle) {
  ToolDrawing d;
  d.length = 0.2;
  d.behind = 0.0;
  d.width = 0.02;
  const auto at0 = toolOutline(0.0, d);
  ASSERT_EQ(at0.size(), 4u);
  EXPECT_NEAR(at0[1].x(), 0.2, 1e-12);
  EXPECT_NEAR(at0[1].y(), -0.01, 1e-12);
  const auto at90 = toolOutline(M_PI / 2, d);
  // The far end's midpoint is at (0, 0.2) when the tool points along y.
  const Eigen::Vector3d tip = 0.5 * (at90[1] + at90[2]);
  EXPECT_NEAR(tip.x(), 0.0, 1e-12);
  EXPECT_NEAR(tip.y(), 0.2, 1e-12);
  for (const auto& p : at90) EXPECT_DOUBLE_EQ(p.z(), 0.0);
}

TEST(PivotScene, SectorSpansItsBoundsAndNoMore) {
  const auto tri = sectorTriangles(0.74, 0.84, 0.1, 0.02);
  ASSERT_EQ(tri.size() % 3, 0u);
  EXPECT_EQ(tri.size(), 15u);  // 0.1 rad in steps of at most 0.02
  double lo = 10, hi = -10;
  for (std::size_t k = 0; k < tri.size(); k += 3) {
    EXPECT_TRUE(tri[k].isZero());
    for (int j = 1; j <= 2; ++j) {
      const double a = std::atan2(tri[k + j].y(), tri[k + j].x());
      lo = std::min(lo, a);
      hi = std::max(hi, a);
      EXPECT_NEAR(tri[k + j].norm(), 0.1, 1e-12);
    }
  }
  EXPECT_NEAR(lo, 0.74, 1e-12);
  EXPECT_NEAR(hi, 0.84, 1e-12);
  EXPECT_EQ(sectorTriangles(0.5, 0.5, 0.1).size(), 3u) << "a zero-width region is one degenerate triangle";
}

TEST(PivotScene, BadGeometryThrows) {
  EXPECT_THROW(toolOutline(std::numeric_limits<double>::quiet_NaN(), ToolDrawing{}), std::invalid_argument);
  ToolDrawing d;
  d.width = 0.0;
  EXPECT_THROW(toolOutline(0.0, d), std::invalid_argument);
  EXPECT_THROW(sectorTriangles(1.0, 0.5, 0.1), std::invalid_argument);
  EXPECT_THROW(sectorTriangles(0.0, 0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(sectorTriangles(0.0, std::numeric_limits<double>::infinity(), 0.1), std::invalid_argument);
}

TEST(PivotScene, FrictionTextCarriesOneSigma) {
  EXPECT_EQ(frictionText(0.00568, 11.976, 0.0004 * 0.0004, 0.36, true, 5),
            "mu 0.00568 +- 0.0004 N m s/rad, xi 12 +- 0.6 N (identified, 5 observations)");
  EXPECT_EQ(frictionText(0.1, 1.0, std::numeric_limits<double>::quiet_NaN(), -1.0, false, 1),
            "mu 0.1 N m s/rad, xi 1 N (not identified, 1 observation)");
}
