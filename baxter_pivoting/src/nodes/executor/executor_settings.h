// The executor's configuration (config/executor.yaml, private parameters) and the shared tool
// radius, read once at start-up; a missing or invalid parameter throws ParameterError naming it.
#pragma once

#include <ros/ros.h>

#include <Eigen/Dense>
#include <string>

#include "baxter_pivoting/execution/pivot_execution.h"

namespace baxter_pivoting {

struct ExecutorTimeouts {
  double joint_states = 0.5;   ///< s without a complete joint state before a goal aborts
  double robot_state = 1.0;    ///< s to wait for the first /robot/state
  double measure = 5.0;        ///< s the tag node may take to find the tool still (its request timeout)
  double plan = 10.0;          ///< s for the planner's answer
  double estimate = 10.0;      ///< s for the estimator's answer
  double reset = 10.0;         ///< s to return to the start pose
  double gripper = 2.0;        ///< s for the gripper to reach a grip or report its id
  double settle = 0.3;         ///< s after the predicted stop before measuring
};

struct ExecutorSettings {
  std::string side;
  std::string base_frame, pivot_frame, tip_link;
  double tool_radius = 0.084;  ///< m, /pivot/tool/radius

  double default_tolerance = 0.05;
  unsigned default_max_attempts = 8;
  PivotGoalLimits limits;

  Eigen::VectorXd start_pose;          ///< rad, chain order
  double start_pose_tolerance = 0.01;  ///< rad, per joint, to count as arrived
  double position_speed_ratio = 0.5;
  double reset_max_velocity = 0.5;      ///< rad/s per joint of the return to the start pose
  double reset_max_acceleration = 1.0;  ///< rad/s^2 per joint (the tool is held only by friction)

  double command_rate = 200.0;  ///< Hz, velocity commands in stage 1/2 (>= 100)
  double kinematics_damping = 0.01;
  double kinematics_horizon = 0.1;
  double min_twist_scale = 0.98;  ///< below this the joint limits bind: abort rather than under-deliver

  double rotation_fraction = 0.0;         ///< of theta_dot_0 from turning the gripper about the pivot axis
  double max_linear_acceleration = 3.0;   ///< m/s^2, stage-1 ramp
  double max_angular_acceleration = 20.0; ///< rad/s^2
  double cruise_time = 0.08;              ///< s at full speed before the stop
  double max_initial_velocity = 6.0;      ///< rad/s the arm delivers from the start pose
  double max_stage1_distance = 0.15;      ///< m of room in front of the start pose

  double arm_stop_duration = 0.03;  ///< s the arm takes to stop from a zero-velocity command
  double stop_hold_time = 0.1;      ///< s of zero velocities before switching to position hold
  double release_sync_offset = 0.0; ///< s after the stop command at which the fingers reach d*

  GripperMapping gripper_mapping;
  GripperTiming gripper_timing;
  double grip_percent = 0.0;
  double gripper_velocity = 100.0;  ///< configure velocity, % (gripper_timing.speed must match it)

  double gravity = 9.81;               ///< m/s^2, along -z of the base frame
  double horizontal_threshold = 0.05;  ///< m/s^2: smaller in-plane gravity counts as horizontal
  std::string plan_method;             ///< empty: the planner's default
  /// While the estimate leaves a friction direction unconstrained, try a finger distance far from
  /// those of this goal's earlier attempts, if that costs no extra step and at most this much
  /// success probability (one finger distance cannot tell viscous from Coulomb friction apart).
  bool vary_finger_distance = true;
  double max_probability_loss = 0.2;

  ExecutorTimeouts timeouts;
  std::string csv_path;  ///< empty: no CSV
};

/// Reads every setting once; throws ParameterError naming the first bad one.
ExecutorSettings loadExecutorSettings(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

}  // namespace baxter_pivoting
