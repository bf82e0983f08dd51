// The executor's configuration (config/executor.yaml, private parameters) and the shared tool
// radius, read once at start-up; a missing, invalid or unknown parameter throws ParameterError
// naming it.
#pragma once

#include <ros/ros.h>

#include <Eigen/Dense>
#include <limits>
#include <string>

#include "baxter_pivoting/execution/pivot_execution.h"

namespace baxter_pivoting {

class ParamReader;

// No defaults here: config/executor.yaml is the one source of every private parameter's meaning
// and default value, and the loader (executor_settings.cpp) holds each one's valid range. A field
// the loader never sets stays NaN (or zero), so a forgotten one fails loudly instead of running
// on a number nobody chose.
constexpr double kFromYaml = std::numeric_limits<double>::quiet_NaN();

// Every private number of config/executor.yaml with a plain range (but timeouts/*), once: the
// settings field, its key and its valid range [min, max], by yaml section. The struct's fields and
// the loader's table are both expanded from this list, so a field cannot be declared without being
// loaded from its key, and the range sits beside the name (the yaml holds meaning and default).
#define BAXTER_PIVOTING_EXECUTOR_RANGED(X)                                         \
  X(start_pose_tolerance, "start_pose_tolerance", 1e-4, 0.2)                       \
  X(position_speed_ratio, "position_speed_ratio", 0.01, 1.0)                       \
  X(reset_max_velocity, "reset/max_velocity", 0.01, 4.0)                           \
  X(reset_max_acceleration, "reset/max_acceleration", 0.01, 100.0)                 \
  /* reach/ */                                                                     \
  X(reach_max_velocity, "reach/max_velocity", 0.01, 4.0)                           \
  X(reach_max_wrist_velocity, "reach/max_wrist_velocity", 0.01, 4.0)               \
  X(reach_max_acceleration, "reach/max_acceleration", 0.01, 100.0)                 \
  X(reach_position_tolerance, "reach/position_tolerance", 1e-4, 0.1)               \
  X(reach_orientation_tolerance, "reach/orientation_tolerance", 1e-4, 0.5)         \
  X(reach_correct_position, "reach/correct_position", 0.0, 0.1)                    \
  X(reach_correct_orientation, "reach/correct_orientation", 0.0, 0.5)              \
  /* the stage-1/2 command loop, kinematics/ */                                    \
  X(command_rate, "command_rate", 100.0, 1000.0)                                   \
  X(kinematics_damping, "kinematics/damping", 0.0, 1.0)                            \
  X(kinematics_horizon, "kinematics/horizon", 0.0, 5.0)                            \
  X(min_twist_scale, "kinematics/min_twist_scale", 0.0, 1.0)                       \
  /* stage1/ */                                                                    \
  X(rotation_fraction, "stage1/rotation_fraction", 0.0, 1.0)                       \
  X(max_linear_acceleration, "stage1/max_linear_acceleration", 0.01, 50.0)         \
  X(max_angular_acceleration, "stage1/max_angular_acceleration", 0.01, 500.0)      \
  X(cruise_time, "stage1/cruise_time", 0.0, 2.0)                                   \
  X(max_initial_velocity, "stage1/max_initial_velocity", 0.01, 100.0)              \
  X(max_stage1_distance, "stage1/max_distance", 0.001, 1.0)                        \
  /* stage2/, gripper/ */                                                          \
  X(arm_stop_duration, "stage2/arm_stop_duration", 0.0, 1.0)                       \
  X(stop_hold_time, "stage2/stop_hold_time", 0.0, 2.0)                             \
  X(release_sync_offset, "stage2/release_sync_offset", -1.0, 1.0)                  \
  X(gripper_velocity, "gripper/configure_velocity", 1.0, 100.0)                    \
  X(grip_percent, "gripper/grip_percent", 0.0, 100.0)                              \
  /* the plane, identification/ */                                                 \
  X(gravity, "gravity", 0.0, 20.0)                                                 \
  X(horizontal_threshold, "horizontal_threshold", 0.0, 5.0)                        \
  X(max_probability_loss, "identification/max_probability_loss", 0.0, 1.0)         \
  X(max_contact_loss, "identification/max_contact_loss", 0.0, 1.0)

#define BAXTER_PIVOTING_EXECUTOR_FIELD(field, key, min, max) double field = kFromYaml;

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
  /// m, the lever L of /pivot/release/coupling for /pivot/tool (dynamics/release_model.h): the
  /// stage-1 law moves the pivot point at L theta_dot_0 (r for the paper's Eq. 7).
  double coupling_length = kFromYaml;
  /// rad/s^2, /pivot/release/stop_deceleration (infinity for release/stop instantaneous), and
  /// whether the envelope's deceleration at the tool's angle replaces it (release/stop envelope):
  /// what an observation reports when the joint states cannot measure the stop.
  double stop_deceleration = kFromYaml;
  bool stop_from_envelope = false;

  // Private (config/executor.yaml), in the yaml's order and under its names.
  double default_tolerance = kFromYaml;
  unsigned default_max_attempts = 0;
  PivotGoalLimits limits;  ///< limits/*; configured_side = side

  Eigen::VectorXd start_pose;  ///< start_pose/<side>, chain order
  BAXTER_PIVOTING_EXECUTOR_RANGED(BAXTER_PIVOTING_EXECUTOR_FIELD)
  GripperMapping gripper_mapping;  ///< /pivot/gripper/* (shared)
  GripperTiming gripper_timing;    ///< gripper/latency, gripper/speed
  std::string plan_method;
  bool vary_finger_distance = false;  ///< identification/vary_finger_distance
  ExecutorTimeouts timeouts;
  std::string csv_path;
};

/// Reads every setting once: the shared ones from `nh` (/pivot), the private ones through
/// `private_reader` (which then knows every key the executor reads). Throws ParameterError naming
/// the first missing or invalid one.
ExecutorSettings loadExecutorSettings(const ros::NodeHandle& nh, ParamReader& private_reader);

}  // namespace baxter_pivoting
