// The rendered tag scene shared by the tag gtests and the tag bench (a testing helper, like
// costmap_2d's testing_helper.h): a 960x540 Kinect-2-like camera 0.35 m above the pivot looking
// down its axis, and a 3 cm tag on the tool's +z face 6 cm along the tool.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "baxter_pivoting/tag/tag_detector.h"
#include "baxter_pivoting/tag/tag_renderer.h"

namespace baxter_pivoting {
namespace testing {

inline PinholeCamera kinectLikeCamera() {
  PinholeCamera c;
  c.width = 960;
  c.height = 540;
  c.fx = c.fy = 540.0;
  c.cx = 479.5;
  c.cy = 269.5;
  return c;
}

/// The detector's intrinsics of the rendering camera (no distortion).
inline CameraIntrinsics intrinsicsOf(const PinholeCamera& p) {
  return CameraIntrinsics{p.width, p.height, p.fx, p.fy, p.cx, p.cy, {}};
}

/// The camera `distance` above the pivot, looking down its axis (camera z = -pivot z), turned a
/// little about it so that image axes and tool angles do not line up.
inline Eigen::Isometry3d pivotTcamera(double distance = 0.35) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << 0.04, 0.03, distance;
  T.linear() = (Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

/// The tag on the tool's +z face, 6 cm along the tool at angle theta (tag z into the tool = -z).
inline Eigen::Isometry3d pivotTtag(double theta) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = T.linear() * Eigen::Vector3d(0.06, 0.0, 0.0);
  T.translation().z() = 0.004;
  return T;
}

}  // namespace testing
}  // namespace baxter_pivoting
