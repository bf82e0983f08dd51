// Draws an AprilTag into a synthetic camera image: the simulator's camera and the tag tests and
// benches use it, so the detector is exercised on the very pixels libapriltag would see.
//
// The tag is libapriltag's own bit pattern (apriltag_to_image, one pixel per cell), warped with a
// homography computed from the exact pinhole projection of the tag plane. To keep sub-pixel corner
// accuracy realistic the tag's region is rendered supersampled and box-filtered down (INTER_AREA),
// i.e. every camera pixel is the average of the tag over its area, as on a real sensor.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <string>

#include "baxter_pivoting/tag/tag_family.h"

namespace baxter_pivoting {

/// An ideal pinhole camera without distortion; pixel centres at integer coordinates (the ROS /
/// OpenCV convention: u = fx x/z + cx).
struct PinholeCamera {
  int width = 960, height = 540;
  double fx, fy, cx, cy;
};

/// Which tag is drawn and how large it is.
struct TagAppearance {
  std::string family = "tag36h11";
  int id = 0;
  double edge_size = 0.03;  // edge of the black square, m (libapriltag's "tag size")
};

class TagRenderer {
 public:
  /// Throws std::invalid_argument (unknown family, id out of range, size <= 0).
  explicit TagRenderer(const TagAppearance&);

  /// mono8 image of the tag (with its white border) at camera_T_tag (libapriltag's tag frame:
  /// x right, y down, z into the tag, origin at the centre), background grey `background`.
  /// The tag is printed on an opaque face: seen from behind, or crossing the plane 1 mm in front
  /// of the camera, it is not drawn. Throws std::invalid_argument for a camera without a positive
  /// size and positive finite focal lengths.
  cv::Mat render(const PinholeCamera&, const Eigen::Isometry3d& camera_T_tag, unsigned char background = 128) const;

  const TagAppearance& appearance() const { return appearance_; }

 private:
  TagAppearance appearance_;
  cv::Mat texture_;          // the tag's cells (white border included), kTexelsPerCell px each
  double texel_size_ = 0.0;  // m per texture pixel on the tag plane
};

}  // namespace baxter_pivoting
