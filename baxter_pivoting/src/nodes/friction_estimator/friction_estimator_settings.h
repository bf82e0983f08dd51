// The friction_estimator's parameters -> its core configuration and observations file: the private
// ones (config/estimator.yaml) through a ParamReader, so that the node refuses keys it does not read
// and a test can check the yaml against the loader (test/ros/estimator_node_params.test).
#pragma once

#include <limits>

#include <string>

#include "baxter_pivoting/estimator/friction_estimator.h"
#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {

struct FrictionEstimatorSettings {
  FrictionEstimatorConfig config;
  std::string observations_file;  // "" = keep none
  /// What an observation's stop_deceleration 0 ("not measured") stands for: /pivot/release/*
  /// (tool.yaml), infinity when the belief is the paper's instantaneous stop.
  double default_stop_deceleration = std::numeric_limits<double>::infinity();
};

/// Reads the shared tool (and gripper, planner grid when set) from `nh` (/pivot) and every key of
/// config/estimator.yaml from `p` (all required but `prior`, whose absence means the shared
/// initial_friction); throws ParameterError naming a missing or invalid one.
FrictionEstimatorSettings loadFrictionEstimatorSettings(const ros::NodeHandle& nh, ParamReader& p);

}  // namespace baxter_pivoting
