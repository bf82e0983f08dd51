// The grasp offset r (the pivot point to the tool's centre of mass) from the tag's place on the tool,
// ROS-free. The tag is fixed to the tool at a known place from its centre of mass (tool/tag_offset,
// along the tool's x), and the pivot point is where the fingers hold it, so the tag's distance
// from the pivot axis along the tool, measured over the still window, gives
//     r = tag_distance - tag_offset.
// Its standard uncertainty combines, as independent errors: the window's scatter over its
// samples (sd / sqrt(n)), the camera's calibration (its position error in the pivot frame), the
// camera's depth error to the tag (scaling the tag's position along its ray:
// depth_sensitivity * depth_sigma) and the tag's placement on the tool.
#pragma once

#include <cstddef>
#include <string>

namespace baxter_pivoting {

struct GraspOffsetConfig {
  double tag_offset = -0.034;        ///< m, the tag centre along the tool's x from its centre of mass
  double tag_offset_sigma = 0.0005;  ///< m, how well that place is known
  double calibration_sigma = 0.001;  ///< m, the camera's position error in the pivot frame (hand-eye)
  double depth_sigma = 0.005;        ///< m, the camera's depth error to the tag
  /// m: a tag centre closer than this to the pivot axis along the tool overlaps the fingers, so its
  /// place is not a measurement of the grasp.
  double min_tag_distance = 0.02;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// The tag's place along the tool over the still window.
struct TagDistanceWindow {
  double median = 0.0;             ///< m
  double stddev = 0.0;             ///< m, the samples' standard deviation
  std::size_t count = 0;           ///< samples
  double depth_sensitivity = 0.0;  ///< m per m of depth error (ToolAngleEstimate::depth_sensitivity)
};

struct GraspOffsetReading {
  bool measured = false;
  std::string message;        ///< why not measured, else how (the terms of sigma)
  double tag_distance = 0.0;  ///< m
  double radius = 0.0;        ///< m, r (NaN when not measured)
  double sigma = 0.0;         ///< m, r's standard uncertainty
};

/// r and its uncertainty from the window; not measured when the window is empty, the tag lies
/// within min_tag_distance of the pivot axis, or r would not be positive.
GraspOffsetReading graspOffsetFromTag(const TagDistanceWindow& window, const GraspOffsetConfig& config);

}  // namespace baxter_pivoting
