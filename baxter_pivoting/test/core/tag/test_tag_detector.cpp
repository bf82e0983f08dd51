// The detector on rendered frames: sub-pixel corners, accurate angles over the tool's range,
// and no detection for a wrong id, a tag cut by the image edge or a partly covered tag.
// Camera distortion is honoured when given.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "baxter_pivoting/tag/tag_detector.h"
#include "baxter_pivoting/tag/tag_geometry.h"
#include "baxter_pivoting/tag/tag_renderer.h"
#include "baxter_pivoting/testing/tag_scene.h"

namespace baxter_pivoting {
namespace {

using testing::intrinsicsOf;
using testing::pivotTcamera;
using testing::pivotTtag;
PinholeCamera pinhole() { return testing::kinectLikeCamera(); }

TagDetectorConfig detectorConfig(int id = 0) {
  TagDetectorConfig c;
  c.id = id;
  c.edge_size = 0.03;
  return c;
}

TagAppearance appearance(int id = 0) {
  TagAppearance a;
  a.id = id;
  a.edge_size = 0.03;
  return a;
}

TEST(TagDetector, CornersWhereTheProjectionPutsThem) {
  const PinholeCamera cam = pinhole();
  const Eigen::Isometry3d camera_T_tag = pivotTcamera().inverse() * pivotTtag(0.9);
  const cv::Mat image = TagRenderer(appearance()).render(cam, camera_T_tag);
  const TagObservation obs = TagDetector(detectorConfig()).detect(image, intrinsicsOf(cam));
  ASSERT_TRUE(obs.found) << obs.reason;
  EXPECT_EQ(obs.id, 0);
  const auto object = tagCornerPoints(0.03);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d p = camera_T_tag * object[k];
    EXPECT_NEAR(obs.corners[k].x(), cam.fx * p.x() / p.z() + cam.cx, 0.2);
    EXPECT_NEAR(obs.corners[k].y(), cam.fy * p.y() / p.z() + cam.cy, 0.2);
  }
  ASSERT_FALSE(obs.poses.empty());
  EXPECT_LT(obs.poses.front().reprojection_error, 0.3);
  EXPECT_NEAR((obs.poses.front().camera_T_tag.translation() - camera_T_tag.translation()).norm(), 0.0, 0.003);
}

TEST(TagDetector, AngleAccurateOverTheToolRange) {
  const PinholeCamera cam = pinhole();
  const TagRenderer renderer(appearance());
  const TagDetector detector(detectorConfig());
  TagGeometryConfig geometry;
  double sum = 0.0, worst = 0.0;
  int n = 0;
  for (double theta = 0.0; theta <= 1.75 + 1e-9; theta += 0.05) {
    const cv::Mat image = renderer.render(cam, pivotTcamera().inverse() * pivotTtag(theta));
    const TagObservation obs = detector.detect(image, intrinsicsOf(cam));
    ASSERT_TRUE(obs.found) << "theta " << theta << ": " << obs.reason;
    std::vector<Eigen::Isometry3d> poses;
    for (const auto& h : obs.poses) poses.push_back(h.camera_T_tag);
    const ToolAngleEstimate e = toolAngleFromTag(poses, pivotTcamera(), geometry);
    ASSERT_TRUE(e.valid) << e.reason;
    const double err = std::abs(wrapAngle(e.angle - theta));
    sum += err;
    worst = std::max(worst, err);
    ++n;
  }
  EXPECT_LT(sum / n, 0.005);
  EXPECT_LT(worst, 0.02);
}

TEST(TagDetector, WrongIdIsNotFound) {
  const PinholeCamera cam = pinhole();
  const cv::Mat image = TagRenderer(appearance(5)).render(cam, pivotTcamera().inverse() * pivotTtag(0.3));
  const TagObservation obs = TagDetector(detectorConfig(0)).detect(image, intrinsicsOf(cam));
  EXPECT_FALSE(obs.found);
  EXPECT_EQ(obs.id, -1);
  EXPECT_TRUE(obs.poses.empty());
  EXPECT_NE(obs.reason.find("other tag"), std::string::npos) << obs.reason;
  // The same image with the detector set to its id: found (so the test above is meaningful).
  EXPECT_TRUE(TagDetector(detectorConfig(5)).detect(image, intrinsicsOf(cam)).found);
}

TEST(TagDetector, TagCutByTheImageEdgeIsNotFound) {
  const PinholeCamera cam = pinhole();
  const TagRenderer renderer(appearance());
  const TagDetector detector(detectorConfig());
  // Face-on, 0.35 m away: the black square is 46 px, the white border 5.8 px. Slide the tag so
  // its left white border is cut by the image edge while the black square stays inside.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double px_per_m = cam.fx / 0.35;
  T.translation() << (-cam.cx + 0.5 * 0.03 * px_per_m + 3.0) / px_per_m, 0.0, 0.35;
  const TagObservation cut = detector.detect(renderer.render(cam, T), intrinsicsOf(cam));
  EXPECT_FALSE(cut.found);
  // Twenty pixels further in it is whole and found.
  T.translation().x() += 20.0 / px_per_m;
  const TagObservation whole = detector.detect(renderer.render(cam, T), intrinsicsOf(cam));
  EXPECT_TRUE(whole.found) << whole.reason;
}

TEST(TagDetector, PartlyCoveredTagIsNotFound) {
  const PinholeCamera cam = pinhole();
  const Eigen::Isometry3d camera_T_tag = pivotTcamera().inverse() * pivotTtag(0.6);
  const cv::Mat image = TagRenderer(appearance()).render(cam, camera_T_tag);
  const TagDetector detector(detectorConfig());
  ASSERT_TRUE(detector.detect(image, intrinsicsOf(cam)).found);
  const Eigen::Vector3d c = camera_T_tag.translation();
  const cv::Point centre(static_cast<int>(cam.fx * c.x() / c.z() + cam.cx), static_cast<int>(cam.fy * c.y() / c.z() + cam.cy));
  // A finger over one corner, a grey object over a third of the pattern, a dark one over the middle.
  const std::vector<std::pair<cv::Rect, int>> covers = {
      {cv::Rect(centre.x - 40, centre.y - 40, 35, 35), 0},
      {cv::Rect(centre.x - 30, centre.y - 30, 60, 20), 128},
      {cv::Rect(centre.x - 12, centre.y - 12, 24, 24), 20},
  };
  for (const auto& [rect, grey] : covers) {
    cv::Mat covered = image.clone();
    cv::rectangle(covered, rect, cv::Scalar(grey), cv::FILLED);
    EXPECT_FALSE(detector.detect(covered, intrinsicsOf(cam)).found) << rect;
  }
}

// A distorted image of the same scene: every distorted pixel takes the undistorted render's value
// at its undistorted position. With the coefficients the pose is as good as without distortion.
TEST(TagDetector, DistortionFromCameraInfoIsHonoured) {
  const PinholeCamera cam = pinhole();
  const Eigen::Isometry3d camera_T_tag = Eigen::Translation3d(0.17, 0.1, 0.35) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  const cv::Mat ideal = TagRenderer(appearance()).render(cam, camera_T_tag);
  const std::vector<double> D = {0.12, -0.25, 0.001, -0.001, 0.1};
  const cv::Matx33d K(cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
  std::vector<cv::Point2f> grid;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) grid.emplace_back(static_cast<float>(u), static_cast<float>(v));
  std::vector<cv::Point2f> undistorted;
  cv::undistortPoints(grid, undistorted, K, D, cv::noArray(), K);
  cv::Mat map(cam.height, cam.width, CV_32FC2, undistorted.data());
  cv::Mat distorted;
  cv::remap(ideal, distorted, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(128));

  const TagDetector detector(detectorConfig());
  CameraIntrinsics with = intrinsicsOf(cam);
  with.distortion = D;
  const TagObservation good = detector.detect(distorted, with);
  ASSERT_TRUE(good.found) << good.reason;
  const double err_with = (good.poses.front().camera_T_tag.translation() - camera_T_tag.translation()).norm();
  EXPECT_LT(err_with, 0.002);
  const TagObservation naive = detector.detect(distorted, intrinsicsOf(cam));
  if (naive.found) {
    const double err_without = (naive.poses.front().camera_T_tag.translation() - camera_T_tag.translation()).norm();
    EXPECT_GT(err_without, 2.0 * err_with);
  }
}

TEST(TagDetector, BadInputThrows) {
  TagDetectorConfig bad = detectorConfig();
  bad.decimation = 0.5;
  EXPECT_THROW(TagDetector{bad}, std::invalid_argument);
  bad = detectorConfig(600);
  EXPECT_THROW(TagDetector{bad}, std::invalid_argument);
  bad = detectorConfig();
  bad.family = "nonsense";
  EXPECT_THROW(TagDetector{bad}, std::invalid_argument);
  const TagDetector detector(detectorConfig());
  CameraIntrinsics cam = intrinsicsOf(pinhole());
  EXPECT_THROW(detector.detect(cv::Mat(100, 100, CV_8UC1, cv::Scalar(128)), cam), std::invalid_argument);
  EXPECT_THROW(detector.detect(cv::Mat(540, 960, CV_8UC3), cam), std::invalid_argument);
  cam.fx = -1.0;
  EXPECT_THROW(detector.detect(cv::Mat(540, 960, CV_8UC1, cv::Scalar(128)), cam), std::invalid_argument);
  cam = intrinsicsOf(pinhole());
  cam.distortion = {0.1, 0.2, 0.3};
  EXPECT_THROW(cam.validate(), std::invalid_argument);
}

TEST(TagDetector, EmptySceneGivesNothing) {
  const TagObservation obs =
      TagDetector(detectorConfig()).detect(cv::Mat(540, 960, CV_8UC1, cv::Scalar(128)), intrinsicsOf(pinhole()));
  EXPECT_FALSE(obs.found);
  EXPECT_NE(obs.reason.find("not seen"), std::string::npos);
}

}  // namespace
}  // namespace baxter_pivoting
