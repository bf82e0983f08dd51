// tag_angle's dynamic_reconfigure servers (see tag_angle_reconfigure.h).
#include "tag_angle_reconfigure.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "baxter_pivoting/ros/reconfigure_keys.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

TagAngleReconfigure::TagAngleReconfigure(const ros::NodeHandle& pnh, const TagAngleNodeConfig& loaded)
    : decimation_(loaded.detector.decimation), stillness_(loaded.stillness) {
  requireReconfigureKeys<TagAngleDetectorConfig>({"decimation"}, "cfg/TagAngleDetector.cfg");
  requireReconfigureKeys<TagAngleStillnessConfig>({"threshold", "window", "min_samples", "jump_threshold", "place_jump"},
                                                  "cfg/TagAngleStillness.cfg");
  // Each server reads its keys from the parameter server (the values just loaded) and calls back
  // once with them: nothing changes at start-up.
  detector_server_ = std::make_unique<dynamic_reconfigure::Server<TagAngleDetectorConfig>>(
      detector_mutex_, ros::NodeHandle(pnh, "detector"));
  detector_server_->setCallback([this](TagAngleDetectorConfig& c, uint32_t level) { onDetector(c, level); });
  stillness_server_ = std::make_unique<dynamic_reconfigure::Server<TagAngleStillnessConfig>>(
      stillness_mutex_, ros::NodeHandle(pnh, "stillness"));
  stillness_server_->setCallback([this](TagAngleStillnessConfig& c, uint32_t level) { onStillness(c, level); });
}

TagAngleChange TagAngleReconfigure::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  TagAngleChange out;
  std::swap(out, pending_);
  return out;
}

void TagAngleReconfigure::onDetector(TagAngleDetectorConfig& config, uint32_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!std::isfinite(config.decimation)) config.decimation = decimation_;  // the range is dynamic_reconfigure's
  if (config.decimation == decimation_) return;
  decimation_ = config.decimation;
  pending_.decimation = decimation_;
  ROS_INFO("tag_angle: reconfigured: detector/decimation %s (from the next measure_angle request)",
           formatNumber(decimation_).c_str());
}

void TagAngleReconfigure::onStillness(TagAngleStillnessConfig& config, uint32_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  StillnessConfig s = stillness_;
  s.threshold = config.threshold;
  s.window = config.window;
  s.min_samples = static_cast<std::size_t>(config.min_samples);
  s.jump_threshold = config.jump_threshold;
  s.place_jump = config.place_jump;
  try {
    s.validate();  // the ranges are dynamic_reconfigure's; jump_threshold must exceed threshold, as at start-up
  } catch (const std::invalid_argument& e) {
    ROS_WARN("tag_angle: stillness not reconfigured (%s): kept threshold %s rad, jump_threshold %s rad", e.what(),
             formatNumber(stillness_.threshold).c_str(), formatNumber(stillness_.jump_threshold).c_str());
    config.threshold = stillness_.threshold;
    config.window = stillness_.window;
    config.min_samples = static_cast<int>(stillness_.min_samples);
    config.jump_threshold = stillness_.jump_threshold;
    config.place_jump = stillness_.place_jump;
    return;
  }
  if (s.threshold == stillness_.threshold && s.window == stillness_.window && s.min_samples == stillness_.min_samples &&
      s.jump_threshold == stillness_.jump_threshold && s.place_jump == stillness_.place_jump)
    return;
  stillness_ = s;
  pending_.stillness = s;
  ROS_INFO("tag_angle: reconfigured: stillness threshold %s rad, window %s s, min_samples %zu, jump_threshold %s rad, "
           "place_jump %s m (from the next measure_angle request)",
           formatNumber(s.threshold).c_str(), formatNumber(s.window).c_str(), s.min_samples,
           formatNumber(s.jump_threshold).c_str(), formatNumber(s.place_jump).c_str());
}

}  // namespace baxter_pivoting
