#include "executor_settings.h"

#include <stdexcept>
#include <vector>

#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {

namespace {
unsigned requireCount(const ros::NodeHandle& nh, const std::string& name, int lo, int hi) {
  const int v = requireParam<int>(nh, name);
  if (v < lo || v > hi)
    throw ParameterError("parameter " + nh.resolveName(name) + " = " + std::to_string(v) + " is outside [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<unsigned>(v);
}
}  // namespace

ExecutorSettings loadExecutorSettings(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  ExecutorSettings s;
  s.side = requireParam<std::string>(nh, "side");
  if (s.side != "left" && s.side != "right")
    throw ParameterError("parameter " + nh.resolveName("side") + " must be left or right (got " + s.side + ")");
  s.tool_radius = requireParamInRange(nh, "tool/radius", 1e-4, 1.0);

  // The robot side shared with the simulator (config/robot.yaml, loaded into /pivot).
  s.base_frame = requireParam<std::string>(nh, "base_frame");
  s.pivot_frame = requireParam<std::string>(nh, "pivot_frame");
  s.tip_link = s.side + "_gripper";

  s.default_tolerance = requireParamInRange(pnh, "default_tolerance", 1e-4, 1.0);
  s.default_max_attempts = requireCount(pnh, "default_max_attempts", 1, 100);
  s.limits.min_target = requireParamInRange(pnh, "limits/min_target", -3.2, 3.2);
  s.limits.max_target = requireParamInRange(pnh, "limits/max_target", s.limits.min_target, 3.2);
  s.limits.max_tolerance = requireParamInRange(pnh, "limits/max_tolerance", s.default_tolerance, 3.2);
  s.limits.max_attempts = requireCount(pnh, "limits/max_attempts", static_cast<int>(s.default_max_attempts), 1000);
  s.limits.configured_side = s.side;

  std::vector<double> pose;
  // Per-side start pose; a launch may override it (e.g. the tilted-gripper test).
  const std::string pose_name = "start_pose/" + s.side;
  if (!pnh.getParam(pose_name, pose)) throw ParameterError("missing parameter " + pnh.resolveName(pose_name));
  if (pose.size() != 7)
    throw ParameterError("parameter " + pnh.resolveName(pose_name) + " must list 7 joint angles (got " +
                         std::to_string(pose.size()) + ")");
  s.start_pose = Eigen::Map<Eigen::VectorXd>(pose.data(), static_cast<Eigen::Index>(pose.size()));
  s.start_pose_tolerance = requireParamInRange(pnh, "start_pose_tolerance", 1e-4, 0.2);
  s.position_speed_ratio = requireParamInRange(pnh, "position_speed_ratio", 0.01, 1.0);
  s.reset_max_velocity = requireParamInRange(pnh, "reset/max_velocity", 0.01, 4.0);
  s.reset_max_acceleration = requireParamInRange(pnh, "reset/max_acceleration", 0.01, 100.0);

  s.command_rate = requireParamInRange(pnh, "command_rate", 100.0, 1000.0);
  s.kinematics_damping = requireParamInRange(pnh, "kinematics/damping", 0.0, 1.0);
  s.kinematics_horizon = requireParamInRange(pnh, "kinematics/horizon", 0.0, 5.0);
  s.min_twist_scale = requireParamInRange(pnh, "kinematics/min_twist_scale", 0.0, 1.0);

  s.rotation_fraction = requireParamInRange(pnh, "stage1/rotation_fraction", 0.0, 1.0);
  s.max_linear_acceleration = requireParamInRange(pnh, "stage1/max_linear_acceleration", 0.01, 50.0);
  s.max_angular_acceleration = requireParamInRange(pnh, "stage1/max_angular_acceleration", 0.01, 500.0);
  s.cruise_time = requireParamInRange(pnh, "stage1/cruise_time", 0.0, 2.0);
  s.max_initial_velocity = requireParamInRange(pnh, "stage1/max_initial_velocity", 0.01, 100.0);
  s.max_stage1_distance = requireParamInRange(pnh, "stage1/max_distance", 0.001, 1.0);

  s.arm_stop_duration = requireParamInRange(pnh, "stage2/arm_stop_duration", 0.0, 1.0);
  s.stop_hold_time = requireParamInRange(pnh, "stage2/stop_hold_time", 0.0, 2.0);
  s.release_sync_offset = requireParamInRange(pnh, "stage2/release_sync_offset", -1.0, 1.0);

  s.gripper_mapping.closed_distance = requireParamInRange(nh, "gripper/closed_distance", 0.0, 0.2);
  s.gripper_mapping.open_distance =
      s.gripper_mapping.closed_distance + 100.0 * requireParamInRange(nh, "gripper/metres_per_percent", 1e-6, 0.002);
  s.gripper_timing.latency = requireParamInRange(pnh, "gripper/latency", 0.0, 2.0);
  s.gripper_timing.speed = requireParamInRange(pnh, "gripper/speed", 1e-4, 10.0);
  s.grip_percent = requireParamInRange(pnh, "gripper/grip_percent", 0.0, 100.0);
  s.gripper_velocity = requireParamInRange(pnh, "gripper/configure_velocity", 1.0, 100.0);
  try {
    s.gripper_mapping.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameter " + pnh.resolveName("gripper") + ": " + e.what());
  }

  s.gravity = requireParamInRange(pnh, "gravity", 0.0, 20.0);
  s.horizontal_threshold = requireParamInRange(pnh, "horizontal_threshold", 0.0, 5.0);
  s.plan_method = optionalParam<std::string>(pnh, "plan_method", "");
  s.vary_finger_distance = requireParam<bool>(pnh, "identification/vary_finger_distance");
  s.max_probability_loss = requireParamInRange(pnh, "identification/max_probability_loss", 0.0, 1.0);

  s.timeouts.joint_states = requireParamInRange(pnh, "timeouts/joint_states", 0.01, 10.0);
  s.timeouts.robot_state = requireParamInRange(pnh, "timeouts/robot_state", 0.01, 10.0);
  s.timeouts.measure = requireParamInRange(pnh, "timeouts/measure", 0.1, 60.0);
  s.timeouts.plan = requireParamInRange(pnh, "timeouts/plan", 0.1, 300.0);
  s.timeouts.estimate = requireParamInRange(pnh, "timeouts/estimate", 0.1, 300.0);
  s.timeouts.reset = requireParamInRange(pnh, "timeouts/reset", 0.1, 60.0);
  s.timeouts.gripper = requireParamInRange(pnh, "timeouts/gripper", 0.1, 30.0);
  s.timeouts.settle = requireParamInRange(pnh, "timeouts/settle", 0.0, 10.0);

  s.csv_path = optionalParam<std::string>(pnh, "csv_path", "");
  return s;
}

}  // namespace baxter_pivoting
