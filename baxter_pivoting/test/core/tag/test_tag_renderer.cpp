// The tag renderer draws what libapriltag detects: the right id, corners where the pinhole
// projection puts them (sub-pixel), nothing when the tag is behind, back-facing or off-image.
#include <gtest/gtest.h>

#include <apriltag/apriltag.h>

#include <array>
#include <cmath>
#include <vector>

#include "baxter_pivoting/tag/tag_renderer.h"
#include "baxter_pivoting/testing/tag_scene.h"

namespace baxter_pivoting {
namespace {

using testing::kinectLikeCamera;

Eigen::Isometry3d poseAt(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << x, y, z;
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

struct Detection {
  int id;
  std::array<Eigen::Vector2d, 4> corners;
};

// Plain libapriltag, independent of the package's detector wrapper.
std::vector<Detection> detect(const cv::Mat& image, const std::string& family_name) {
  TagFamilyPtr family = createTagFamily(family_name);
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family(detector, family.get());
  detector->quad_decimate = 1.0;
  detector->nthreads = 1;
  image_u8_t im{image.cols, image.rows, static_cast<int32_t>(image.step), image.data};
  zarray_t* found = apriltag_detector_detect(detector, &im);
  std::vector<Detection> out;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det;
    zarray_get(found, i, &det);
    Detection d;
    d.id = det->id;
    for (int k = 0; k < 4; ++k) d.corners[k] = Eigen::Vector2d(det->p[k][0], det->p[k][1]);
    out.push_back(d);
  }
  apriltag_detections_destroy(found);
  apriltag_detector_destroy(detector);
  return out;
}

// libapriltag 3.3 (with refine_edges, its default) reports pixel coordinates whose pixel centres
// are at i + 0.5, half a pixel off the pinhole / OpenCV convention the renderer uses (measured:
// mean offset 0.50 px, rms 0.06 px about it, on random poses at every decimation).
constexpr double kAprilTagPixelOffset = 0.5;

// libapriltag's corner order in the tag frame (x right, y down): (-1, 1), (1, 1), (1, -1), (-1, -1)
// times half the edge, as used by its own pose estimate.
std::array<Eigen::Vector2d, 4> projectedCorners(const PinholeCamera& camera, const Eigen::Isometry3d& T, double edge) {
  const double h = edge / 2.0;
  const std::array<Eigen::Vector3d, 4> tag = {Eigen::Vector3d(-h, h, 0), Eigen::Vector3d(h, h, 0),
                                              Eigen::Vector3d(h, -h, 0), Eigen::Vector3d(-h, -h, 0)};
  std::array<Eigen::Vector2d, 4> px;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d p = T * tag[k];
    px[k] = Eigen::Vector2d(camera.fx * p.x() / p.z() + camera.cx, camera.fy * p.y() / p.z() + camera.cy) +
            Eigen::Vector2d::Constant(kAprilTagPixelOffset);
  }
  return px;
}

void expectDetectedAt(const TagAppearance& appearance, const Eigen::Isometry3d& T, double tolerance_px) {
  const PinholeCamera camera = kinectLikeCamera();
  const TagRenderer renderer(appearance);
  const cv::Mat image = renderer.render(camera, T);
  ASSERT_EQ(image.type(), CV_8UC1);
  ASSERT_EQ(image.cols, camera.width);
  ASSERT_EQ(image.rows, camera.height);
  const std::vector<Detection> found = detect(image, appearance.family);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].id, appearance.id);
  const auto expected = projectedCorners(camera, T, appearance.edge_size);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(found[0].corners[k].x(), expected[k].x(), tolerance_px) << "corner " << k;
    EXPECT_NEAR(found[0].corners[k].y(), expected[k].y(), tolerance_px) << "corner " << k;
  }
}

TEST(TagRenderer, FaceOnTagIsDetectedWithItsIdAndCorners) {
  TagAppearance appearance;
  appearance.id = 7;
  expectDetectedAt(appearance, poseAt(0.0, 0.0, 0.4, 0, 0, 0), 0.2);
}

TEST(TagRenderer, RotatedAndTiltedTagsHaveSubPixelCorners) {
  TagAppearance appearance;
  appearance.id = 3;
  for (double yaw = -3.0; yaw <= 3.0; yaw += 0.75) {
    SCOPED_TRACE(yaw);
    expectDetectedAt(appearance, poseAt(0.05, -0.03, 0.45, 0.3, -0.2, yaw), 0.2);
  }
}

TEST(TagRenderer, OffCentreTagAndOtherFamily) {
  TagAppearance appearance;
  appearance.family = "tag25h9";
  appearance.id = 11;
  appearance.edge_size = 0.05;
  expectDetectedAt(appearance, poseAt(-0.25, 0.12, 0.6, -0.1, 0.25, 1.0), 0.2);
}

TEST(TagRenderer, OutsideTheTagIsTheBackground) {
  TagAppearance appearance;
  const cv::Mat image = TagRenderer(appearance).render(kinectLikeCamera(), poseAt(0, 0, 0.4, 0, 0, 0), 90);
  EXPECT_EQ(image.at<unsigned char>(0, 0), 90);
  EXPECT_EQ(image.at<unsigned char>(539, 959), 90);
  // The tag's centre region holds black and white cells, not the background.
  double lo, hi;
  cv::minMaxLoc(image(cv::Rect(460, 250, 40, 40)), &lo, &hi);
  EXPECT_LT(lo, 40.0);
  EXPECT_GT(hi, 215.0);
}

TEST(TagRenderer, TagBehindBackFacingOrOffImageIsNotDrawn) {
  TagAppearance appearance;
  const TagRenderer renderer(appearance);
  const PinholeCamera camera = kinectLikeCamera();
  const auto isBlank = [](const cv::Mat& im) { return cv::countNonZero(im != 128) == 0; };
  EXPECT_TRUE(isBlank(renderer.render(camera, poseAt(0, 0, -0.4, 0, 0, 0))));      // behind the camera
  EXPECT_TRUE(isBlank(renderer.render(camera, poseAt(0, 0, 0.4, M_PI, 0, 0))));    // its back to the camera
  EXPECT_TRUE(isBlank(renderer.render(camera, poseAt(2.0, 0, 0.4, 0, 0, 0))));     // far right of the view
  EXPECT_FALSE(isBlank(renderer.render(camera, poseAt(0.35, 0, 0.4, 0, 0, 0))));  // cut by the edge: drawn
}

TEST(TagRenderer, RejectsBadAppearanceAndCamera) {
  TagAppearance unknown;
  unknown.family = "tag99h99";
  EXPECT_THROW(TagRenderer{unknown}, std::invalid_argument);
  TagAppearance bad_id;
  bad_id.id = 587;  // tag36h11 has ids 0..586
  EXPECT_THROW(TagRenderer{bad_id}, std::invalid_argument);
  bad_id.id = -1;
  EXPECT_THROW(TagRenderer{bad_id}, std::invalid_argument);
  TagAppearance bad_size;
  bad_size.edge_size = 0.0;
  EXPECT_THROW(TagRenderer{bad_size}, std::invalid_argument);
  TagAppearance last;
  last.id = 586;
  EXPECT_NO_THROW(TagRenderer{last});

  PinholeCamera camera = kinectLikeCamera();
  camera.fx = 0.0;
  EXPECT_THROW(TagRenderer(TagAppearance{}).render(camera, poseAt(0, 0, 0.4, 0, 0, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace baxter_pivoting
