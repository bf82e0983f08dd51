// The executor's keys an operator may tune while it runs (config/schema.yaml `reconfigure: true`;
// cfg/Executor.cfg, cfg/ExecutorGrasp.cfg): dynamic_reconfigure servers in the node's private
// namespace (~ for default_tolerance and default_max_attempts, ~grasp for measure), which start
// from the values the node loaded and set the same parameters when they change. A change is only
// stored here: the executor takes it at the next goal's acceptance, never during a goal.
#pragma once

#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>

#include <boost/thread/recursive_mutex.hpp>
#include <memory>
#include <mutex>

#include "baxter_pivoting/ExecutorConfig.h"
#include "baxter_pivoting/ExecutorGraspConfig.h"
#include "executor_settings.h"

namespace baxter_pivoting {

/// What a goal takes from the reconfigurable keys when it is accepted.
struct ExecutorLiveSettings {
  double default_tolerance = 0.0;     ///< rad, default_tolerance
  unsigned default_max_attempts = 0;  ///< default_max_attempts
  bool measure_grasp = true;          ///< grasp/measure
};

class ExecutorReconfigure {
 public:
  /// Servers in `pnh` (the executor's private namespace); starts from `loaded`, whose limits/*
  /// bound the defaults as at start-up (a larger default is clamped to the limit, with a warning).
  ExecutorReconfigure(const ros::NodeHandle& pnh, const ExecutorSettings& loaded);

  /// The settings the next goal runs with (thread-safe).
  ExecutorLiveSettings current() const;

 private:
  void onExecutor(ExecutorConfig& config, uint32_t level);
  void onGrasp(ExecutorGraspConfig& config, uint32_t level);

  const double max_tolerance_;    ///< limits/max_tolerance
  const unsigned max_attempts_;   ///< limits/max_attempts
  mutable std::mutex mutex_;
  ExecutorLiveSettings live_;
  boost::recursive_mutex executor_mutex_, grasp_mutex_;  // the servers' own
  std::unique_ptr<dynamic_reconfigure::Server<ExecutorConfig>> executor_server_;
  std::unique_ptr<dynamic_reconfigure::Server<ExecutorGraspConfig>> grasp_server_;
};

}  // namespace baxter_pivoting
