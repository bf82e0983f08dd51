// FingerGeometry: the pivot from the named fingers, the same place the old launch file put it on
// our URDF, and bad geometry refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "baxter_pivoting/kinematics/finger_geometry.h"

using namespace baxter_pivoting;

TEST(FingerGeometry, ExtendedNarrowPivotIs15mmBehindTheTips) {
  const FingerGeometry g;  // extended_narrow, 0.1127 m
  const Eigen::Isometry3d t = handTPivot(g);
  // hand -> tip 0.025 + 0.02 + 0.1127 = 0.1577 m (baxter_interface.md section 3), contact 15 mm back.
  EXPECT_NEAR(g.tipDistance(), 0.1577, 1e-12);
  EXPECT_NEAR((t.translation() - Eigen::Vector3d(0, 0, 0.1427)).norm(), 0.0, 1e-12);
  // The orientation the pivot frame always had: quaternion (x y z w) = (-0.5 -0.5 -0.5 0.5).
  const Eigen::Quaterniond q(t.linear());
  EXPECT_NEAR(std::abs(q.dot(Eigen::Quaterniond(0.5, -0.5, -0.5, -0.5))), 1.0, 1e-12);
  // Axes: z closes the fingers (hand y), x approaches (hand z).
  EXPECT_NEAR((t.linear().col(2) - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((t.linear().col(0) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(FingerGeometry, StandardFingersPutThePivotNearerTheWrist) {
  FingerGeometry g;
  g.finger_type = "standard_wide";
  g.finger_length = fingerLengthOf("standard_wide");
  EXPECT_DOUBLE_EQ(g.finger_length, 0.075);
  EXPECT_NEAR(handTPivot(g).translation().z(), 0.025 + 0.02 + 0.075 - 0.015, 1e-12);
}

TEST(FingerGeometry, BadGeometryThrows) {
  FingerGeometry g;
  g.finger_length = 0.075;  // extended_narrow's is 0.1127
  EXPECT_THROW(handTPivot(g), std::invalid_argument);
  g.finger_type = "custom";
  EXPECT_NO_THROW(handTPivot(g));
  g.finger_type = "paddle";
  EXPECT_THROW(g.validate(), std::invalid_argument);
  EXPECT_THROW(fingerLengthOf("custom"), std::invalid_argument);
  FingerGeometry h;
  h.contact_depth = 0.2;
  EXPECT_THROW(h.validate(), std::invalid_argument);
  h = FingerGeometry{};
  h.gripper_base = -0.01;
  EXPECT_THROW(h.validate(), std::invalid_argument);
  h = FingerGeometry{};
  h.finger_base = std::nan("");
  EXPECT_THROW(h.validate(), std::invalid_argument);
}
