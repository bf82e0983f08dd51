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
  double start_pose_tolerance = kFromYaml;
  double position_speed_ratio = kFromYaml;
  double reset_max_velocity = kFromYaml;      ///< reset/max_velocity
  double reset_max_acceleration = kFromYaml;  ///< reset/max_acceleration
  double reach_max_velocity = kFromYaml;      ///< reach/max_velocity (shoulder and elbow)
  double reach_max_wrist_velocity = kFromYaml;  ///< reach/max_wrist_velocity (w0, w1, w2)
  double reach_max_acceleration = kFromYaml;  ///< reach/max_acceleration
  double reach_position_tolerance = kFromYaml;     ///< reach/position_tolerance
  double reach_orientation_tolerance = kFromYaml;  ///< reach/orientation_tolerance
  double reach_correct_position = kFromYaml;       ///< reach/correct_position
  double reach_correct_orientation = kFromYaml;    ///< reach/correct_orientation

  double command_rate = kFromYaml;
  double kinematics_damping = kFromYaml;  ///< kinematics/damping
  double kinematics_horizon = kFromYaml;  ///< kinematics/horizon
  double min_twist_scale = kFromYaml;     ///< kinematics/min_twist_scale

  double rotation_fraction = kFromYaml;         ///< stage1/rotation_fraction
  double max_linear_acceleration = kFromYaml;   ///< stage1/max_linear_acceleration
  double max_angular_acceleration = kFromYaml;  ///< stage1/max_angular_acceleration
  double cruise_time = kFromYaml;               ///< stage1/cruise_time
  double max_initial_velocity = kFromYaml;      ///< stage1/max_initial_velocity
  double max_stage1_distance = kFromYaml;       ///< stage1/max_distance

  double arm_stop_duration = kFromYaml;    ///< stage2/arm_stop_duration
  double stop_hold_time = kFromYaml;       ///< stage2/stop_hold_time
  double release_sync_offset = kFromYaml;  ///< stage2/release_sync_offset

  GripperMapping gripper_mapping;  ///< /pivot/gripper/* (shared)
  GripperTiming gripper_timing;    ///< gripper/latency, gripper/speed
  double grip_percent = kFromYaml;      ///< gripper/grip_percent
  double gripper_velocity = kFromYaml;  ///< gripper/configure_velocity

  double gravity = kFromYaml;
  double horizontal_threshold = kFromYaml;
  std::string plan_method;
  bool vary_finger_distance = false;       ///< identification/vary_finger_distance
  double max_probability_loss = kFromYaml; ///< identification/max_probability_loss
  double max_contact_loss = kFromYaml;     ///< identification/max_contact_loss

  ExecutorTimeouts timeouts;
  std::string csv_path;
};

/// Reads every setting once: the shared ones from `nh` (/pivot), the private ones through
/// `private_reader` (which then knows every key the executor reads). Throws ParameterError naming
/// the first missing or invalid one.
ExecutorSettings loadExecutorSettings(const ros::NodeHandle& nh, ParamReader& private_reader);

}  // namespace baxter_pivoting
