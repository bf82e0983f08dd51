// AprilTag detection and planar pose for one configured tag, ROS-free.
//
// Wraps libapriltag (quad detection, decoding) and OpenCV (undistortion, IPPE pose). Only a tag
// that is unambiguously the configured one, seen whole with its white border inside the image and
// decoded without bit errors, counts as found; everything else is reported as not found with the
// reason, so that no caller ever turns a doubtful detection into an angle.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace baxter_pivoting {

/// The camera's calibration as in sensor_msgs/CameraInfo: pinhole K and OpenCV-ordered distortion
/// (plumb_bob k1 k2 p1 p2 k3, or rational_polynomial's 8); empty or all zero = none.
struct CameraIntrinsics {
  int width = 0, height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  std::vector<double> distortion;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

struct TagDetectorConfig {
  std::string family = "tag36h11";
  int id = 0;
  double edge_size = 0.03;            // m, edge of the black square
  double decimation = 1.0;            // libapriltag quad_decimate (>= 1); faster, less range
  int threads = 1;                    // libapriltag worker threads
  double sharpening = 0.25;           // libapriltag decode_sharpening
  double blur = 0.0;                  // libapriltag quad_sigma, px (0 = none)
  int max_hamming = 0;                // corrected bits accepted; > 0 lets a partly covered tag through
  double min_decision_margin = 20.0;  // libapriltag decision margin below which a decode is doubted
  double edge_margin = 2.0;           // px the whole tag (white border included) must keep from the image edge
  double max_reprojection_error = 1.0;  // px, rms of the four corners for the better pose

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// One solution of the planar pose problem (a square seen in perspective has two).
struct TagPoseHypothesis {
  Eigen::Isometry3d camera_T_tag = Eigen::Isometry3d::Identity();  // libapriltag tag frame
  double reprojection_error = 0.0;                                 // px rms over the four corners
};

struct TagObservation {
  bool found = false;
  std::string reason;  // why not found (empty when found)
  int id = -1;         // the configured id when found
  // Corners in pixels, pixel centres at integer coordinates (OpenCV / ROS convention), in
  // libapriltag's order: tag-frame (-s/2, s/2), (s/2, s/2), (s/2, -s/2), (-s/2, -s/2).
  std::array<Eigen::Vector2d, 4> corners;
  double decision_margin = 0.0;
  std::vector<TagPoseHypothesis> poses;  // one or two, best reprojection first
};

/// libapriltag 3.3 with refine_edges (always on here) reports pixel coordinates whose pixel centres
/// sit at i + 0.5; the detector subtracts this to return OpenCV / ROS coordinates. Measured on
/// rendered tags: mean offset 0.50 px, rms 0.06 px about it, at decimation 1 to 3.
constexpr double kAprilTagPixelOffset = 0.5;

/// The four tag-frame corner points in libapriltag's (and SOLVEPNP_IPPE_SQUARE's) order.
std::array<Eigen::Vector3d, 4> tagCornerPoints(double edge_size);

class TagDetector {
 public:
  /// Throws std::invalid_argument for an invalid configuration (unknown family, id out of range ...).
  explicit TagDetector(const TagDetectorConfig& config);
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  /// Detects the configured tag in a mono8 image taken by `camera` (whose size must match).
  /// Not thread-safe: one call at a time per detector.
  TagObservation detect(const cv::Mat& mono8, const CameraIntrinsics& camera) const;

  const TagDetectorConfig& config() const { return config_; }

 private:
  struct Impl;
  TagDetectorConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace baxter_pivoting
