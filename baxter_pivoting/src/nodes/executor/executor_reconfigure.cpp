// The executor's dynamic_reconfigure servers (see executor_reconfigure.h).
#include "executor_reconfigure.h"

#include <cmath>
#include <string>

#include "baxter_pivoting/ros/reconfigure_keys.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

ExecutorReconfigure::ExecutorReconfigure(const ros::NodeHandle& pnh, const ExecutorSettings& loaded)
    : max_tolerance_(loaded.limits.max_tolerance), max_attempts_(loaded.limits.max_attempts) {
  live_.default_tolerance = loaded.default_tolerance;
  live_.default_max_attempts = loaded.default_max_attempts;
  live_.measure_grasp = loaded.measure_grasp;
  requireReconfigureKeys<ExecutorConfig>({"default_tolerance", "default_max_attempts"}, "cfg/Executor.cfg");
  requireReconfigureKeys<ExecutorGraspConfig>({"measure"}, "cfg/ExecutorGrasp.cfg");
  // Each server reads its keys from the parameter server (the values just loaded) and calls back
  // once with them: the start-up settings, unchanged.
  executor_server_ = std::make_unique<dynamic_reconfigure::Server<ExecutorConfig>>(executor_mutex_, pnh);
  executor_server_->setCallback([this](ExecutorConfig& c, uint32_t level) { onExecutor(c, level); });
  grasp_server_ = std::make_unique<dynamic_reconfigure::Server<ExecutorGraspConfig>>(
      grasp_mutex_, ros::NodeHandle(pnh, "grasp"));
  grasp_server_->setCallback([this](ExecutorGraspConfig& c, uint32_t level) { onGrasp(c, level); });
}

ExecutorLiveSettings ExecutorReconfigure::current() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return live_;
}

void ExecutorReconfigure::onExecutor(ExecutorConfig& config, uint32_t) {
  // The schema's range is dynamic_reconfigure's (already clamped); the limits are the loader's
  // other condition on these keys (limits/max_tolerance, limits/max_attempts at least the default).
  if (!std::isfinite(config.default_tolerance)) {
    std::lock_guard<std::mutex> lock(mutex_);
    config.default_tolerance = live_.default_tolerance;  // NaN passes dynamic_reconfigure's clamp
  }
  if (config.default_tolerance > max_tolerance_) {
    ROS_WARN("executor: default_tolerance %s rad is above limits/max_tolerance: %s rad",
             formatNumber(config.default_tolerance).c_str(), formatNumber(max_tolerance_).c_str());
    config.default_tolerance = max_tolerance_;
  }
  if (config.default_max_attempts > static_cast<int>(max_attempts_)) {
    ROS_WARN("executor: default_max_attempts %d is above limits/max_attempts: %u", config.default_max_attempts,
             max_attempts_);
    config.default_max_attempts = static_cast<int>(max_attempts_);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const unsigned attempts = static_cast<unsigned>(config.default_max_attempts);
  if (config.default_tolerance == live_.default_tolerance && attempts == live_.default_max_attempts) return;
  live_.default_tolerance = config.default_tolerance;
  live_.default_max_attempts = attempts;
  ROS_INFO("executor: reconfigured: default_tolerance %s rad, default_max_attempts %u (from the next goal)",
           formatNumber(live_.default_tolerance).c_str(), live_.default_max_attempts);
}

void ExecutorReconfigure::onGrasp(ExecutorGraspConfig& config, uint32_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (config.measure == live_.measure_grasp) return;
  live_.measure_grasp = config.measure;
  ROS_INFO("executor: reconfigured: grasp/measure %s (from the next goal)", config.measure ? "true" : "false");
}

}  // namespace baxter_pivoting
