// The tool angle from synthetic tag poses: whole range, both signs, both tag faces, mounting
// offset, reference direction, tilt errors, the planar ambiguity; and the stillness window.
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/tag/tag_geometry.h"

namespace baxter_pivoting {
namespace {

Eigen::Isometry3d rotZ(double a) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

// A camera 0.4 m above the pivot (+z side), looking down the axis, slightly off it and rolled.
Eigen::Isometry3d cameraAbove() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << 0.03, -0.02, 0.4;
  T.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return T;
}

// The tag on the tool at theta: on the face towards +z (its z, into the tool, along -z) unless
// `z_along_axis`; its x at `mounting` from the tool's direction; 6 cm along the tool.
Eigen::Isometry3d pivotTtag(double theta, double mounting, bool z_along_axis) {
  Eigen::Isometry3d on_tool = Eigen::Isometry3d::Identity();
  on_tool.translation() << 0.06, 0.0, z_along_axis ? -0.004 : 0.004;
  if (!z_along_axis) on_tool.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // Tag x at `mounting` about +z from the tool x, whatever the face: rotate about the pivot z.
  return rotZ(theta) * rotZ(mounting) * on_tool;
}

std::vector<Eigen::Isometry3d> seenFrom(const Eigen::Isometry3d& pivot_T_camera, const Eigen::Isometry3d& pivot_T_tag) {
  return {pivot_T_camera.inverse() * pivot_T_tag};
}

TEST(WrapAngle, IntoHalfOpenInterval) {
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.5 - 4 * M_PI), -0.5, 1e-12);
  EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-15);
}

TEST(ToolAngle, WholeRangeBothSignsBothFacesWithMountingOffset) {
  for (bool z_along_axis : {false, true}) {
    for (double mounting : {0.0, 0.7, -2.5}) {
      TagGeometryConfig config;
      config.mounting_offset = mounting;
      for (double theta = -3.1; theta <= 3.1; theta += 0.1) {
        SCOPED_TRACE(::testing::Message() << "face " << z_along_axis << " mounting " << mounting << " theta " << theta);
        const ToolAngleEstimate e =
            toolAngleFromTag(seenFrom(cameraAbove(), pivotTtag(theta, mounting, z_along_axis)), cameraAbove(), config);
        ASSERT_TRUE(e.valid) << e.reason;
        EXPECT_NEAR(wrapAngle(e.angle - theta), 0.0, 1e-9);
        EXPECT_NEAR(e.tilt, 0.0, 1e-6);
      }
    }
  }
}

TEST(ToolAngle, SignIsRightHandedAboutThePivotAxis) {
  TagGeometryConfig config;
  // Tool turned +0.5 about +z moves its tip from +x towards +y.
  const ToolAngleEstimate e = toolAngleFromTag(seenFrom(cameraAbove(), pivotTtag(0.5, 0.0, false)), cameraAbove(), config);
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.angle, 0.5, 1e-9);
  EXPECT_GT(e.pivot_T_tag.translation().y(), 0.0);
}

TEST(ToolAngle, ReferenceDirectionSetsZero) {
  TagGeometryConfig config;
  config.reference_direction = Eigen::Vector2d(0.0, 2.0);  // theta = 0 along pivot +y
  const ToolAngleEstimate e =
      toolAngleFromTag(seenFrom(cameraAbove(), pivotTtag(M_PI / 2 + 0.3, 0.0, false)), cameraAbove(), config);
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.angle, 0.3, 1e-9);
}

TEST(ToolAngle, TiltErrorOnlyAffectsTheAngleToSecondOrder) {
  TagGeometryConfig config;
  const double theta = 1.2;
  for (double axis_dir = 0.0; axis_dir < M_PI; axis_dir += 0.4) {
    // An out-of-plane error of 0.05 rad (~3 deg, like a face-on IPPE error) about an in-plane axis.
    const Eigen::Vector3d axis(std::cos(axis_dir), std::sin(axis_dir), 0.0);
    Eigen::Isometry3d tilted = pivotTtag(theta, 0.0, false);
    tilted.linear() = Eigen::AngleAxisd(0.05, axis).toRotationMatrix() * tilted.linear();
    const ToolAngleEstimate e = toolAngleFromTag(seenFrom(cameraAbove(), tilted), cameraAbove(), config);
    ASSERT_TRUE(e.valid);
    EXPECT_NEAR(e.tilt, 0.05, 1e-9);
    EXPECT_LT(std::abs(e.angle - theta), 0.05 * 0.05);  // << the tilt itself
  }
}

// IPPE's second solution: the tag normal mirrored about the line of sight, tilted away from the
// axis, with an in-plane angle a little off. The axis constraint must pick the right one, in any order.
TEST(ToolAngle, AmbiguityResolvedByThePivotAxis) {
  TagGeometryConfig config;
  const double theta = 0.8;
  Eigen::Isometry3d truth = pivotTtag(theta, 0.0, false);
  Eigen::Isometry3d mirror = truth;
  mirror.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix() *
                    rotZ(0.04).linear() * truth.linear();
  const Eigen::Isometry3d cam = cameraAbove();
  for (bool mirror_first : {true, false}) {
    std::vector<Eigen::Isometry3d> hyps = {cam.inverse() * truth, cam.inverse() * mirror};
    if (mirror_first) std::swap(hyps[0], hyps[1]);
    const ToolAngleEstimate e = toolAngleFromTag(hyps, cam, config, 0.79 + 0.04 /* misleading continuity */);
    ASSERT_TRUE(e.valid);
    EXPECT_FALSE(e.ambiguous);
    EXPECT_EQ(e.hypothesis, mirror_first ? 1u : 0u);
    EXPECT_NEAR(e.angle, theta, 1e-9);
  }
}

TEST(ToolAngle, EquallyTiltedHypothesesResolvedByContinuity) {
  TagGeometryConfig config;
  const Eigen::Isometry3d cam = cameraAbove();
  Eigen::Isometry3d a = pivotTtag(0.50, 0.0, false), b = pivotTtag(0.56, 0.0, false);
  a.linear() = Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitX()).toRotationMatrix() * a.linear();
  b.linear() = Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitY()).toRotationMatrix() * b.linear();
  const std::vector<Eigen::Isometry3d> hyps = {cam.inverse() * a, cam.inverse() * b};
  const ToolAngleEstimate near_b = toolAngleFromTag(hyps, cam, config, 0.57);
  ASSERT_TRUE(near_b.valid);
  EXPECT_TRUE(near_b.ambiguous);
  EXPECT_NEAR(near_b.angle, 0.56, 2e-3);
  const ToolAngleEstimate near_a = toolAngleFromTag(hyps, cam, config, 0.49);
  EXPECT_NEAR(near_a.angle, 0.50, 2e-3);
}

TEST(ToolAngle, TagNotAboutThePivotAxisIsRejected) {
  TagGeometryConfig config;
  config.max_tilt = 0.3;
  Eigen::Isometry3d off = pivotTtag(0.4, 0.0, false);
  off.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()).toRotationMatrix() * off.linear();
  const ToolAngleEstimate e = toolAngleFromTag(seenFrom(cameraAbove(), off), cameraAbove(), config);
  EXPECT_FALSE(e.valid);
  EXPECT_NE(e.reason.find("tilted"), std::string::npos);
  EXPECT_FALSE(toolAngleFromTag({}, cameraAbove(), config).valid);
}

TEST(ToolAngle, BadConfigThrows) {
  TagGeometryConfig config;
  config.reference_direction = Eigen::Vector2d::Zero();
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config = TagGeometryConfig();
  config.max_tilt = 0.0;
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

StillnessConfig stillness() {
  StillnessConfig c;
  c.threshold = 0.005;
  c.window = 0.5;
  c.min_samples = 5;
  c.jump_threshold = 0.3;
  return c;
}

// Feeds `angle(t)` at 30 Hz from t0 for `duration` s; returns the last time fed.
template <typename F>
double feed(AngleTracker& tracker, double t0, double duration, F angle) {
  double t = t0;
  for (int i = 0; t0 + i / 30.0 <= t0 + duration + 1e-9; ++i) {
    t = t0 + i / 30.0;
    tracker.add(t, angle(t));
  }
  return t;
}

TEST(AngleTracker, StillOnlyAfterAFullWindowWithinThreshold) {
  AngleTracker tracker(stillness());
  double t = feed(tracker, 0.0, 0.4, [](double) { return 1.0; });
  EXPECT_FALSE(tracker.stationary());  // window not yet covered
  t = feed(tracker, t + 1 / 30.0, 0.2, [](double) { return 1.0; });
  EXPECT_TRUE(tracker.stationary());
  EXPECT_NEAR(*tracker.median(), 1.0, 1e-12);
  EXPECT_NEAR(tracker.spread(), 0.0, 1e-12);
}

// A camera that delivers fewer than min_samples frames per window (5 frames, a 0.25 s window, 12 Hz):
// the window grows to the last min_samples frames instead of never holding enough.
TEST(AngleTracker, ASlowCameraIsStillAfterMinSamplesFrames) {
  StillnessConfig config = stillness();
  config.window = 0.25;
  config.min_samples = 5;
  AngleTracker tracker(config);
  for (int i = 0; i < 4; ++i) tracker.add(i / 12.0, 0.4);
  EXPECT_FALSE(tracker.stationary());  // 0.25 s covered, but only 4 frames
  tracker.add(4 / 12.0, 0.4);
  EXPECT_TRUE(tracker.stationary());
  EXPECT_EQ(tracker.size(), 5u);
  // Motion in any of the last min_samples frames keeps it from being still.
  tracker.add(5 / 12.0, 0.45);
  for (int i = 6; i < 9; ++i) {
    tracker.add(i / 12.0, 0.45);
    EXPECT_FALSE(tracker.stationary()) << "frame " << i;  // frame 4's 0.4 is still in the window
  }
  tracker.add(9 / 12.0, 0.45);
  EXPECT_TRUE(tracker.stationary());
  EXPECT_NEAR(*tracker.median(), 0.45, 1e-12);
}

TEST(AngleTracker, RotatingToolIsNotStillThenStillAfterItStops) {
  AngleTracker tracker(stillness());
  double t = feed(tracker, 0.0, 1.0, [](double) { return 0.2; });
  ASSERT_TRUE(tracker.stationary());
  // Turning at 1 rad/s: 0.033 rad per frame, under the jump threshold, over the stillness one.
  t = feed(tracker, t + 1 / 30.0, 0.5, [t](double s) { return 0.2 + (s - t); });
  EXPECT_FALSE(tracker.stationary());
  EXPECT_GT(tracker.spread(), 0.4);
  const double stop = *tracker.lastAngle();
  t = feed(tracker, t + 1 / 30.0, 0.3, [stop](double) { return stop; });
  EXPECT_FALSE(tracker.stationary());  // the window still holds the motion
  feed(tracker, t + 1 / 30.0, 0.5, [stop](double) { return stop; });
  EXPECT_TRUE(tracker.stationary());
  EXPECT_NEAR(*tracker.median(), stop, 1e-12);
}

TEST(AngleTracker, NoiseWithinThresholdIsStillAndMedianIgnoresIt) {
  AngleTracker tracker(stillness());
  int k = 0;
  feed(tracker, 0.0, 1.0, [&k](double) { return 0.7 + ((k++ % 3) - 1) * 0.002; });
  EXPECT_TRUE(tracker.stationary());
  EXPECT_NEAR(tracker.spread(), 0.004, 1e-12);
  EXPECT_NEAR(*tracker.median(), 0.7, 1e-12);
}

TEST(AngleTracker, MissingFrameRestartsTheWindow) {
  AngleTracker tracker(stillness());
  double t = feed(tracker, 0.0, 1.0, [](double) { return 0.3; });
  ASSERT_TRUE(tracker.stationary());
  EXPECT_EQ(tracker.add(t + 0.03, std::nullopt), SampleVerdict::kMissing);
  EXPECT_FALSE(tracker.stationary());
  EXPECT_EQ(tracker.size(), 0u);
  EXPECT_FALSE(tracker.lastAngle().has_value());
}

TEST(AngleTracker, GapOrTimeGoingBackRestarts) {
  AngleTracker tracker(stillness());
  double t = feed(tracker, 0.0, 1.0, [](double) { return 0.3; });
  tracker.add(t + 2.0, 0.3);  // nothing watched for 2 s
  EXPECT_EQ(tracker.size(), 1u);
  feed(tracker, 10.0, 1.0, [](double) { return 0.3; });
  ASSERT_TRUE(tracker.stationary());
  tracker.add(5.0, 0.3);
  EXPECT_EQ(tracker.size(), 1u);
}

TEST(AngleTracker, SingleJumpFromStillToolIsFlaggedAndDropped) {
  AngleTracker tracker(stillness());
  double t = feed(tracker, 0.0, 1.0, [](double) { return 0.5; });
  ASSERT_TRUE(tracker.stationary());
  EXPECT_EQ(tracker.add(t + 1 / 30.0, 1.4), SampleVerdict::kImplausibleJump);
  EXPECT_TRUE(tracker.stationary());  // not averaged in
  EXPECT_NEAR(tracker.spread(), 0.0, 1e-12);
  EXPECT_EQ(tracker.add(t + 2 / 30.0, 0.5), SampleVerdict::kAccepted);
  EXPECT_TRUE(tracker.stationary());
  EXPECT_NEAR(*tracker.median(), 0.5, 1e-12);
}

TEST(AngleTracker, ConfirmedJumpIsRealMotion) {
  AngleTracker tracker(stillness());
  double t = feed(tracker, 0.0, 1.0, [](double) { return 0.5; });
  EXPECT_EQ(tracker.add(t + 1 / 30.0, 1.4), SampleVerdict::kImplausibleJump);
  EXPECT_EQ(tracker.add(t + 2 / 30.0, 1.45), SampleVerdict::kAccepted);
  EXPECT_FALSE(tracker.stationary());
  EXPECT_EQ(tracker.size(), 2u);
  EXPECT_NEAR(*tracker.lastAngle(), 1.45, 1e-12);
}

TEST(AngleTracker, StillAcrossTheWrap) {
  AngleTracker tracker(stillness());
  int k = 0;
  feed(tracker, 0.0, 1.0, [&k](double) { return (k++ % 2) ? M_PI - 0.001 : -M_PI + 0.001; });
  EXPECT_TRUE(tracker.stationary());
  EXPECT_NEAR(tracker.spread(), 0.002, 1e-9);
  EXPECT_NEAR(std::abs(*tracker.median()), M_PI, 0.0011);
}

TEST(AngleTracker, BadConfigThrows) {
  StillnessConfig c = stillness();
  c.window = 0.0;
  EXPECT_THROW(AngleTracker{c}, std::invalid_argument);
  c = stillness();
  c.jump_threshold = c.threshold / 2;
  EXPECT_THROW(AngleTracker{c}, std::invalid_argument);
}

}  // namespace
}  // namespace baxter_pivoting
