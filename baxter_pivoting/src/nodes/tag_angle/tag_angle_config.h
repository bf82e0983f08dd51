// tag_angle's private parameters (config/camera.yaml), read once at start-up into the core's
// configuration types. A missing or invalid parameter throws ParameterError naming it.
#pragma once

#include <ros/ros.h>

#include <string>
#include <vector>

#include "baxter_pivoting/ros/params.h"
#include "baxter_pivoting/tag/tag_detector.h"
#include "baxter_pivoting/tag/tag_geometry.h"

namespace baxter_pivoting {

struct TagAngleNodeConfig {
  TagDetectorConfig detector;
  TagGeometryConfig geometry;
  StillnessConfig stillness;
  std::string pivot_frame = "pivot";
  std::string tool_frame = "tool";
  std::string tag_frame = "tool_tag";  // the measured tag, a child of the camera's frame
  double transform_timeout = 0.05;  // s to wait for the camera -> pivot transform at an image stamp
  double measure_timeout = 5.0;     // s, measure_angle's default wait
  double camera_info_timeout = 2.0;  // s without camera_info before it counts as missing
  int max_image_pixels = 2400000;    // larger frames are refused before any processing
};

inline int requireIntInRange(const ros::NodeHandle& nh, const std::string& name, int lo, int hi) {
  const int v = requireParam<int>(nh, name);
  if (v < lo || v > hi)
    throw ParameterError("parameter " + nh.resolveName(name) + " = " + std::to_string(v) + " is outside [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

inline TagAngleNodeConfig loadTagAngleConfig(const ros::NodeHandle& pnh) {
  TagAngleNodeConfig c;
  TagDetectorConfig& d = c.detector;
  d.family = requireParam<std::string>(pnh, "tag/family");
  d.id = requireIntInRange(pnh, "tag/id", 0, 1 << 20);
  d.edge_size = requireParamInRange(pnh, "tag/edge_size", 1e-4, 10.0);
  d.decimation = requireParamInRange(pnh, "detector/decimation", 1.0, 8.0);
  d.threads = requireIntInRange(pnh, "detector/threads", 1, 64);
  d.sharpening = requireParamInRange(pnh, "detector/sharpening", 0.0, 10.0);
  d.blur = requireParamInRange(pnh, "detector/blur", 0.0, 10.0);
  d.max_hamming = requireIntInRange(pnh, "detector/max_hamming", 0, 2);
  d.min_decision_margin = requireParamInRange(pnh, "detector/min_decision_margin", 0.0, 255.0);
  d.edge_margin = requireParamInRange(pnh, "detector/edge_margin", 0.0, 100.0);
  d.max_reprojection_error = requireParamInRange(pnh, "detector/max_reprojection_error", 1e-3, 100.0);

  TagGeometryConfig& g = c.geometry;
  g.mounting_offset = requireParamInRange(pnh, "geometry/mounting_offset", -2 * M_PI, 2 * M_PI);
  const auto ref = requireParam<std::vector<double>>(pnh, "geometry/reference_direction");
  if (ref.size() != 2 || !std::isfinite(ref[0]) || !std::isfinite(ref[1]) || std::hypot(ref[0], ref[1]) < 1e-9)
    throw ParameterError("parameter " + pnh.resolveName("geometry/reference_direction") +
                         " must be a non-zero [x, y] direction in the pivot frame");
  g.reference_direction = Eigen::Vector2d(ref[0], ref[1]);
  g.max_tilt = requireParamInRange(pnh, "geometry/max_tilt", 1e-3, M_PI / 2);
  g.ambiguity_tilt_margin = requireParamInRange(pnh, "geometry/ambiguity_tilt_margin", 0.0, 1.0);

  StillnessConfig& s = c.stillness;
  s.threshold = requireParamInRange(pnh, "stillness/threshold", 1e-6, 1.0);
  s.window = requireParamInRange(pnh, "stillness/window", 1e-3, 60.0);
  s.min_samples = static_cast<std::size_t>(requireIntInRange(pnh, "stillness/min_samples", 2, 100000));
  s.jump_threshold = requireParamInRange(pnh, "stillness/jump_threshold", 1e-6, M_PI);
  if (s.jump_threshold <= s.threshold)
    throw ParameterError("parameter " + pnh.resolveName("stillness/jump_threshold") + " must exceed " +
                         pnh.resolveName("stillness/threshold"));

  c.pivot_frame = optionalParam<std::string>(pnh, "pivot_frame", c.pivot_frame);
  c.tool_frame = optionalParam<std::string>(pnh, "tool_frame", c.tool_frame);
  c.tag_frame = optionalParam<std::string>(pnh, "tag_frame", c.tag_frame);
  if (c.pivot_frame.empty() || c.tool_frame.empty() || c.tag_frame.empty() || c.pivot_frame == c.tool_frame ||
      c.tag_frame == c.pivot_frame || c.tag_frame == c.tool_frame)
    throw ParameterError("parameters " + pnh.resolveName("pivot_frame") + ", " + pnh.resolveName("tool_frame") + " and " +
                         pnh.resolveName("tag_frame") + " must be distinct non-empty frame names");
  c.transform_timeout = requireParamInRange(pnh, "transform_timeout", 0.0, 5.0);
  c.measure_timeout = requireParamInRange(pnh, "measure_timeout", 0.01, 600.0);
  c.camera_info_timeout = requireParamInRange(pnh, "camera_info_timeout", 0.1, 60.0);
  c.max_image_pixels = requireIntInRange(pnh, "max_image_pixels", 1, 100000000);

  // The core re-checks what it needs (e.g. the family name and the id's range).
  try {
    TagDetector check(d);
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameters " + pnh.resolveName("tag") + ": " + e.what());
  }
  return c;
}

}  // namespace baxter_pivoting
