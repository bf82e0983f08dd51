// The executor's loader: one line (or table row) per key, in config/executor.yaml's order, each with
// its valid range (the yaml holds the meaning and the default; nothing here repeats them).
#include "executor_settings.h"

#include "baxter_pivoting/ros/release_params.h"

#include <stdexcept>
#include <vector>

#include "baxter_pivoting/ros/params.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {
Eigen::VectorXd startPose(ParamReader& p, const std::string& side) {
  // One pose per side in the yaml; a launch may override it (e.g. the tilted-gripper test).
  const std::string name = "start_pose/" + side;
  p.allow(std::string("start_pose/") + (side == "left" ? "right" : "left"));
  std::vector<double> pose = p.require<std::vector<double>>(name);
  if (pose.size() != 7)
    throw ParameterError("parameter " + p.resolve(name) + " must list 7 joint angles (got " +
                         formatNumber(pose.size()) + ")");
  return Eigen::Map<Eigen::VectorXd>(pose.data(), static_cast<Eigen::Index>(pose.size()));
}
}  // namespace

ExecutorSettings loadExecutorSettings(const ros::NodeHandle& nh, ParamReader& p) {
  ExecutorSettings s;
  // ---- Shared (/pivot) ----
  s.side = requireParam<std::string>(nh, "side");
  if (s.side != "left" && s.side != "right")
    throw ParameterError("parameter " + nh.resolveName("side") + " must be left or right (got " + s.side + ")");
  s.tool_radius = requireParamInRange(nh, "tool/radius", 1e-4, 1.0);
  const ReleaseBelief release = loadReleaseBelief(nh);
  try {
    s.coupling_length = couplingLength(loadToolParameters(nh), release.coupling);
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameters " + nh.resolveName("tool") + ": " + e.what());
  }
  s.stop_deceleration = release.stop.deceleration;
  s.stop_from_envelope = release.stop_from_envelope;
  s.base_frame = requireParam<std::string>(nh, "base_frame");
  s.pivot_frame = requireParam<std::string>(nh, "pivot_frame");
  s.tip_link = s.side + "_gripper";
  s.gripper_mapping.closed_distance = requireParamInRange(nh, "gripper/closed_distance", 0.0, 0.2);
  s.gripper_mapping.open_distance =
      s.gripper_mapping.closed_distance + 100.0 * requireParamInRange(nh, "gripper/metres_per_percent", 1e-6, 0.002);
  s.gripper_mapping = validated(nh, "gripper", s.gripper_mapping);

  // ---- Private (config/executor.yaml) ----
  s.default_tolerance = p.inRange("default_tolerance", 1e-4, 1.0);
  s.default_max_attempts = static_cast<unsigned>(p.intInRange("default_max_attempts", 1, 100));
  s.limits.min_target = p.inRange("limits/min_target", -3.2, 3.2);
  s.limits.max_target = p.inRange("limits/max_target", s.limits.min_target, 3.2);
  s.limits.max_tolerance = p.inRange("limits/max_tolerance", s.default_tolerance, 3.2);
  s.limits.max_attempts =
      static_cast<unsigned>(p.intInRange("limits/max_attempts", static_cast<int>(s.default_max_attempts), 1000));
  s.limits.configured_side = s.side;

  s.start_pose = startPose(p, s.side);
  p.inRangeAll({{"start_pose_tolerance", &s.start_pose_tolerance, 1e-4, 0.2},
                {"position_speed_ratio", &s.position_speed_ratio, 0.01, 1.0},
                {"reset/max_velocity", &s.reset_max_velocity, 0.01, 4.0},
                {"reset/max_acceleration", &s.reset_max_acceleration, 0.01, 100.0},
                {"reach/max_velocity", &s.reach_max_velocity, 0.01, 4.0},
                {"reach/max_wrist_velocity", &s.reach_max_wrist_velocity, 0.01, 4.0},
                {"reach/max_acceleration", &s.reach_max_acceleration, 0.01, 100.0},
                {"reach/position_tolerance", &s.reach_position_tolerance, 1e-4, 0.1},
                {"reach/orientation_tolerance", &s.reach_orientation_tolerance, 1e-4, 0.5},
                {"reach/correct_position", &s.reach_correct_position, 0.0, 0.1},
                {"reach/correct_orientation", &s.reach_correct_orientation, 0.0, 0.5},

                {"command_rate", &s.command_rate, 100.0, 1000.0},
                {"kinematics/damping", &s.kinematics_damping, 0.0, 1.0},
                {"kinematics/horizon", &s.kinematics_horizon, 0.0, 5.0},
                {"kinematics/min_twist_scale", &s.min_twist_scale, 0.0, 1.0},

                {"stage1/rotation_fraction", &s.rotation_fraction, 0.0, 1.0},
                {"stage1/max_linear_acceleration", &s.max_linear_acceleration, 0.01, 50.0},
                {"stage1/max_angular_acceleration", &s.max_angular_acceleration, 0.01, 500.0},
                {"stage1/cruise_time", &s.cruise_time, 0.0, 2.0},
                {"stage1/max_initial_velocity", &s.max_initial_velocity, 0.01, 100.0},
                {"stage1/max_distance", &s.max_stage1_distance, 0.001, 1.0},

                {"stage2/arm_stop_duration", &s.arm_stop_duration, 0.0, 1.0},
                {"stage2/stop_hold_time", &s.stop_hold_time, 0.0, 2.0},
                {"stage2/release_sync_offset", &s.release_sync_offset, -1.0, 1.0},

                {"gripper/configure_velocity", &s.gripper_velocity, 1.0, 100.0},
                {"gripper/latency", &s.gripper_timing.latency, 0.0, 2.0},
                {"gripper/speed", &s.gripper_timing.speed, 1e-4, 10.0},
                {"gripper/grip_percent", &s.grip_percent, 0.0, 100.0},

                {"gravity", &s.gravity, 0.0, 20.0},
                {"horizontal_threshold", &s.horizontal_threshold, 0.0, 5.0}});
  s.plan_method = p.require<std::string>("plan_method");
  s.vary_finger_distance = p.require<bool>("identification/vary_finger_distance");
  s.max_probability_loss = p.inRange("identification/max_probability_loss", 0.0, 1.0);
  s.max_contact_loss = p.inRange("identification/max_contact_loss", 0.0, 1.0);

  ExecutorTimeouts& t = s.timeouts;
  p.inRangeAll({{"timeouts/joint_states", &t.joint_states, 0.01, 10.0},
                {"timeouts/robot_state", &t.robot_state, 0.01, 10.0},
                {"timeouts/measure", &t.measure, 0.1, 60.0},
                {"timeouts/plan", &t.plan, 0.1, 300.0},
                {"timeouts/estimate", &t.estimate, 0.1, 300.0},
                {"timeouts/reset", &t.reset, 0.1, 60.0},
                {"timeouts/gripper", &t.gripper, 0.1, 30.0},
                {"timeouts/settle", &t.settle, 0.0, 10.0}});

  s.csv_path = p.require<std::string>("csv_path");
  return s;
}

}  // namespace baxter_pivoting
