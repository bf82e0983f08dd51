// tag_angle's private parameters (config/camera.yaml), read once at start-up into the core's
// configuration types through a ParamReader (the node then refuses keys nothing read; the test
// tag_angle_node_params.test checks the yaml against this loader). A missing or invalid parameter
// throws ParameterError naming it.
#pragma once

#include <ros/ros.h>

#include <string>
#include <vector>

#include "baxter_pivoting/ros/params.h"
#include "baxter_pivoting/tag/grasp_offset.h"
#include "baxter_pivoting/tag/tag_detector.h"
#include "baxter_pivoting/tag/tag_geometry.h"

namespace baxter_pivoting {

struct TagAngleNodeConfig {
  TagDetectorConfig detector;
  TagGeometryConfig geometry;
  StillnessConfig stillness;
  GraspOffsetConfig grasp;  ///< tag_offset(_sigma) shared (/pivot/tool), the rest private (grasp/*)
  // Meanings and defaults: config/camera.yaml.
  std::string pivot_frame, tool_frame;
  std::string tag_frame;  // the measured tag, a child of the camera's frame
  double transform_timeout = 0.0;
  double measure_timeout = 0.0;
  double camera_info_timeout = 0.0;
  int max_image_pixels = 0;
};

/// Reads every key of config/camera.yaml through `p` (all required: the yaml holds the defaults),
/// each with its range here, and the tag's place on the tool from `shared` (/pivot/tool/tag_offset,
/// tag_offset_sigma).
inline TagAngleNodeConfig loadTagAngleConfig(ParamReader& p, const ros::NodeHandle& shared) {
  TagAngleNodeConfig c;
  TagDetectorConfig& d = c.detector;
  d.family = p.require<std::string>("tag/family");
  d.id = p.intInRange("tag/id", 0, 1 << 20);
  p.inRangeAll({{"tag/edge_size", &d.edge_size, 1e-4, 10.0}, {"detector/decimation", &d.decimation, 1.0, 8.0}});
  d.threads = p.intInRange("detector/threads", 1, 64);
  p.inRangeAll({{"detector/sharpening", &d.sharpening, 0.0, 10.0}, {"detector/blur", &d.blur, 0.0, 10.0}});
  d.max_hamming = p.intInRange("detector/max_hamming", 0, 2);
  p.inRangeAll({{"detector/min_decision_margin", &d.min_decision_margin, 0.0, 255.0},
                {"detector/edge_margin", &d.edge_margin, 0.0, 100.0},
                {"detector/max_reprojection_error", &d.max_reprojection_error, 1e-3, 100.0}});

  TagGeometryConfig& g = c.geometry;
  g.mounting_offset = p.inRange("geometry/mounting_offset", -2 * M_PI, 2 * M_PI);
  const auto ref = p.require<std::vector<double>>("geometry/reference_direction");
  if (ref.size() != 2 || !std::isfinite(ref[0]) || !std::isfinite(ref[1]) || std::hypot(ref[0], ref[1]) < 1e-9)
    throw ParameterError("parameter " + p.resolve("geometry/reference_direction") +
                         " must be a non-zero [x, y] direction in the pivot frame");
  g.reference_direction = Eigen::Vector2d(ref[0], ref[1]);
  g.max_tilt = p.inRange("geometry/max_tilt", 1e-3, M_PI / 2);
  g.ambiguity_tilt_margin = p.inRange("geometry/ambiguity_tilt_margin", 0.0, 1.0);

  GraspOffsetConfig& go = c.grasp;
  go.tag_offset = requireParamInRange(shared, "tool/tag_offset", -2.0, 2.0);
  go.tag_offset_sigma = requireParamInRange(shared, "tool/tag_offset_sigma", 0.0, 0.1);
  p.inRangeAll({{"grasp/calibration_sigma", &go.calibration_sigma, 0.0, 0.1},
                {"grasp/depth_sigma", &go.depth_sigma, 0.0, 0.5},
                {"grasp/min_tag_distance", &go.min_tag_distance, 0.0, 1.0}});

  StillnessConfig& s = c.stillness;
  s.threshold = p.inRange("stillness/threshold", 1e-6, 1.0);
  s.window = p.inRange("stillness/window", 1e-3, 60.0);
  s.min_samples = static_cast<std::size_t>(p.intInRange("stillness/min_samples", 2, 100000));
  s.jump_threshold = p.inRange("stillness/jump_threshold", 1e-6, M_PI);
  s.place_jump = p.inRange("stillness/place_jump", 1e-4, 1.0);
  if (s.jump_threshold <= s.threshold)
    throw ParameterError("parameter " + p.resolve("stillness/jump_threshold") + " must exceed " +
                         p.resolve("stillness/threshold"));

  c.pivot_frame = p.require<std::string>("pivot_frame");
  c.tool_frame = p.require<std::string>("tool_frame");
  c.tag_frame = p.require<std::string>("tag_frame");
  if (c.pivot_frame.empty() || c.tool_frame.empty() || c.tag_frame.empty() || c.pivot_frame == c.tool_frame ||
      c.tag_frame == c.pivot_frame || c.tag_frame == c.tool_frame)
    throw ParameterError("parameters " + p.resolve("pivot_frame") + ", " + p.resolve("tool_frame") + " and " +
                         p.resolve("tag_frame") + " must be distinct non-empty frame names");
  c.transform_timeout = p.inRange("transform_timeout", 0.0, 5.0);
  c.measure_timeout = p.inRange("measure_timeout", 0.01, 600.0);
  c.camera_info_timeout = p.inRange("camera_info_timeout", 0.1, 60.0);
  c.max_image_pixels = p.intInRange("max_image_pixels", 1, 100000000);

  // The core re-checks what it needs (e.g. the family name and the id's range).
  try {
    TagDetector check(d);
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameters " + p.resolve("tag") + ": " + e.what());
  }
  return c;
}

}  // namespace baxter_pivoting
