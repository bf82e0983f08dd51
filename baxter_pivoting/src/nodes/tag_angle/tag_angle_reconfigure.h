// tag_angle's keys an operator may tune while it runs (config/schema.yaml `reconfigure: true`;
// cfg/TagAngleDetector.cfg, cfg/TagAngleStillness.cfg): dynamic_reconfigure servers in ~detector
// (decimation) and ~stillness (threshold, window, min_samples, jump_threshold, place_jump), which
// start from the values the node loaded and set the same parameters when they change. A change is
// only stored here: the node takes it at the start of the next measure_angle request, never while
// one waits for a still tool.
#pragma once

#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>

#include <boost/thread/recursive_mutex.hpp>
#include <memory>
#include <mutex>
#include <optional>

#include "baxter_pivoting/TagAngleDetectorConfig.h"
#include "baxter_pivoting/TagAngleStillnessConfig.h"
#include "baxter_pivoting/tag/tag_geometry.h"
#include "tag_angle_config.h"

namespace baxter_pivoting {

/// What changed since the last take(): a new decimation, new stillness settings (each empty: none).
struct TagAngleChange {
  std::optional<double> decimation;
  std::optional<StillnessConfig> stillness;
};

class TagAngleReconfigure {
 public:
  /// Servers under `pnh` (tag_angle's private namespace), starting from `loaded`.
  TagAngleReconfigure(const ros::NodeHandle& pnh, const TagAngleNodeConfig& loaded);

  /// The changes not taken yet (thread-safe).
  TagAngleChange take();

 private:
  void onDetector(TagAngleDetectorConfig& config, uint32_t level);
  /// Refuses (keeps all the previous values on) a jump_threshold not above threshold, as the loader does.
  void onStillness(TagAngleStillnessConfig& config, uint32_t level);

  std::mutex mutex_;
  double decimation_;            ///< the latest accepted, taken or not
  StillnessConfig stillness_;    ///< likewise
  TagAngleChange pending_;
  boost::recursive_mutex detector_mutex_, stillness_mutex_;  // the servers' own
  std::unique_ptr<dynamic_reconfigure::Server<TagAngleDetectorConfig>> detector_server_;
  std::unique_ptr<dynamic_reconfigure::Server<TagAngleStillnessConfig>> stillness_server_;
};

}  // namespace baxter_pivoting
