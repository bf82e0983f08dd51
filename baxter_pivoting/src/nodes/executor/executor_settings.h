// The executor's configuration (config/executor.yaml, private parameters) and the shared tool
// radius, read once at start-up; a missing, invalid or unknown parameter throws ParameterError
// naming it.
#pragma once

#include <ros/ros.h>

#include <Eigen/Dense>
#include <limits>
#include <string>

#include "baxter_pivoting/execution/gripper_mapping.h"
#include "baxter_pivoting/execution/gripper_timing.h"
#include "baxter_pivoting/execution/pivot_goal.h"

namespace baxter_pivoting {

class ParamReader;

// No defaults here: config/executor.yaml is the one source of every private parameter's meaning
// and default value; executor_parameters.def (the plain numbers) and the loader
// (executor_settings.cpp, the rest) hold each one's valid range. A field
// the loader never sets stays NaN (or zero), so a forgotten one fails loudly instead of running
// on a number nobody chose.
constexpr double kFromYaml = std::numeric_limits<double>::quiet_NaN();


struct ExecutorTimeouts {  // s; yaml: timeouts/*
  double joint_states = kFromYaml;
  double robot_state = kFromYaml;
  double measure = kFromYaml;
  double plan = kFromYaml;
  double estimate = kFromYaml;
  double reset = kFromYaml;
  double gripper = kFromYaml;
  double settle = kFromYaml;
};

struct ExecutorSettings {
  // Shared with the other nodes (in /pivot: config/tool.yaml, config/robot.yaml, the launch's side).
  std::string side;
  std::string base_frame, pivot_frame, tip_link;
  double tool_radius = kFromYaml;  ///< m, /pivot/tool/radius
  double tool_d0 = kFromYaml;      ///< m, /pivot/tool/d0
  double finger_sigma = kFromYaml; ///< m, /pivot/finger_sigma: the d0 fit's floor
  /// m, the lever L of /pivot/release/coupling for /pivot/tool (dynamics/release_model.h): the
  /// stage-1 law moves the pivot point at L theta_dot_0 (r for the paper's Eq. 7).
  double coupling_length = kFromYaml;
  /// rad/s^2, /pivot/release/stop_deceleration (infinity for release/stop instantaneous), and
  /// whether the envelope's deceleration at the tool's angle replaces it (release/stop envelope):
  /// what an observation reports when the joint states cannot measure the stop.
  double stop_deceleration = kFromYaml;
  bool stop_from_envelope = false;
  /// release/stop_split: observations carry the measured split of theta_dot_0 (turn, along the
  /// tool) for the release model; false: none (the whole stop across the tool).
  bool stop_split = true;

  // Private (config/executor.yaml), in the yaml's order and under its names.
  double default_tolerance = kFromYaml;
  unsigned default_max_attempts = 0;
  PivotGoalLimits limits;  ///< limits/*; configured_side = side


  // One double per line of executor_parameters.def, NaN until the loader sets it.
#define BAXTER_PIVOTING_EXECUTOR_PARAMETER(field, key, min, max) double field = kFromYaml;
#include "executor_parameters.def"
  GripperMapping gripper_mapping;  ///< /pivot/gripper/{closed_distance,metres_per_percent} (shared)
  GripperTiming gripper_timing;    ///< /pivot/gripper/{latency,speed} (shared)
  double grip_percent = kFromYaml;  ///< /pivot/gripper/grip_percent (shared)
  double max_contact_loss = kFromYaml;  ///< /pivot/max_contact_loss (shared): a probe above it is refused
  Eigen::VectorXd start_pose;       ///< /pivot/start_pose/<side> (shared), chain order
  std::string plan_method;
  bool vary_finger_distance = false;  ///< identification/vary_finger_distance
  bool closest_if_unreachable = false;  ///< identification/closest_if_unreachable
  bool moves_in_velocity_mode = false;  ///< moves_in_velocity_mode
  bool measure_grasp = true;            ///< grasp/measure
  ExecutorTimeouts timeouts;
  std::string csv_path;
};

/// Reads every setting once: the shared ones from `nh` (/pivot), the private ones through
/// `private_reader` (which then knows every key the executor reads). Throws ParameterError naming
/// the first missing or invalid one.
ExecutorSettings loadExecutorSettings(const ros::NodeHandle& nh, ParamReader& private_reader);

}  // namespace baxter_pivoting
