// Unit tests for the grasp offset from the tag (grasp_offset.h) and the tag's place along the tool
// (tag_geometry.h): r from the tag's place, its uncertainty's terms, the refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/tag/grasp_offset.h"
#include "baxter_pivoting/tag/tag_geometry.h"

using namespace baxter_pivoting;

namespace {
TagDistanceWindow window(double median, double sd = 0.0, std::size_t n = 8, double depth_sensitivity = 0.0) {
  TagDistanceWindow w;
  w.median = median;
  w.stddev = sd;
  w.count = n;
  w.depth_sensitivity = depth_sensitivity;
  return w;
}
}  // namespace

TEST(GraspOffset, RIsTheTagsPlaceLessItsOffsetFromTheCentreOfMass) {
  GraspOffsetConfig c;
  c.tag_offset = -0.034;
  const GraspOffsetReading g = graspOffsetFromTag(window(0.07), c);
  ASSERT_TRUE(g.measured) << g.message;
  EXPECT_NEAR(g.radius, 0.104, 1e-12);
  EXPECT_DOUBLE_EQ(g.tag_distance, 0.07);
}

TEST(GraspOffset, TheUncertaintyAddsScatterCalibrationDepthAndPlacementInQuadrature) {
  GraspOffsetConfig c;
  c.calibration_sigma = 0.001;
  c.tag_offset_sigma = 0.0005;
  c.depth_sigma = 0.005;
  // 16 samples of sd 0.4 mm: 0.1 mm; depth: 0.1 m/m x 5 mm = 0.5 mm.
  const GraspOffsetReading g = graspOffsetFromTag(window(0.05, 0.0004, 16, 0.1), c);
  ASSERT_TRUE(g.measured);
  EXPECT_NEAR(g.sigma, std::sqrt(1e-8 + 1e-6 + 0.25e-6 + 0.25e-6), 1e-12);
  // Each term counts: no calibration error, a smaller sigma.
  c.calibration_sigma = 0.0;
  EXPECT_LT(graspOffsetFromTag(window(0.05, 0.0004, 16, 0.1), c).sigma, g.sigma - 1e-4);
}

TEST(GraspOffset, ATagAtThePivotIsNoMeasurementAndSaysWhy) {
  GraspOffsetConfig c;
  c.min_tag_distance = 0.02;
  const GraspOffsetReading g = graspOffsetFromTag(window(0.004), c);
  EXPECT_FALSE(g.measured);
  EXPECT_TRUE(std::isnan(g.radius));
  EXPECT_NE(g.message.find("min_tag_distance"), std::string::npos) << g.message;
}

TEST(GraspOffset, NoSamplesOrACentreOfMassBehindThePivotIsNoMeasurement) {
  GraspOffsetConfig c;
  EXPECT_FALSE(graspOffsetFromTag(window(0.05, 0.0, 0), c).measured);
  c.tag_offset = 0.06;  // the tag 6 cm beyond the centre of mass, seen 5 cm from the pivot: r < 0
  const GraspOffsetReading g = graspOffsetFromTag(window(0.05), c);
  EXPECT_FALSE(g.measured);
  EXPECT_NE(g.message.find("tool/tag_offset"), std::string::npos) << g.message;
}

TEST(GraspOffset, TheTagsPlaceAlongTheToolFollowsTheToolsAngle) {
  // A camera 0.35 m up the pivot axis looking down it; the tag 0.07 m along the tool at 0.6 rad.
  TagGeometryConfig config;
  const double theta = 0.6, along = 0.07;
  Eigen::Isometry3d pivot_T_camera = Eigen::Isometry3d::Identity();
  pivot_T_camera.translation() = Eigen::Vector3d(0.0, 0.0, 0.35);
  pivot_T_camera.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::Isometry3d pivot_T_tag = Eigen::Isometry3d::Identity();
  pivot_T_tag.translation() = Eigen::Vector3d(along * std::cos(theta), along * std::sin(theta), 0.0);
  pivot_T_tag.linear() = (Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const ToolAngleEstimate e = toolAngleFromTag({pivot_T_camera.inverse() * pivot_T_tag}, pivot_T_camera, config);
  ASSERT_TRUE(e.valid) << e.reason;
  EXPECT_NEAR(e.angle, theta, 1e-9);
  EXPECT_NEAR(e.tag_distance, along, 1e-9);
  // A depth error scales the tag's place by along / depth.
  EXPECT_NEAR(e.depth_sensitivity, along / 0.35, 1e-9);
}

TEST(GraspOffset, TheTrackerAveragesTheTagsPlaceOverTheStillWindow) {
  StillnessConfig s;
  s.window = 0.2;
  s.min_samples = 3;
  AngleTracker t(s);
  for (int i = 0; i < 10; ++i) t.add(0.05 * i, 0.3, 0.05 + (i % 2 ? 0.001 : -0.001));
  const auto stats = t.distanceStats();
  ASSERT_TRUE(stats);
  EXPECT_NEAR(stats->median, 0.05, 0.0011);  // one of the two places
  EXPECT_GT(stats->stddev, 5e-4);
  EXPECT_EQ(stats->count, t.size());
  // The tool moved in the fingers (its angle unchanged): the window restarts from the new place.
  t.add(0.5, 0.3, 0.065);
  ASSERT_TRUE(t.distanceStats());
  EXPECT_EQ(t.distanceStats()->count, 1u);
  EXPECT_DOUBLE_EQ(t.distanceStats()->median, 0.065);
  t.add(0.6, std::nullopt);  // a frame without the tag restarts the window, and its places
  EXPECT_FALSE(t.distanceStats());
}
