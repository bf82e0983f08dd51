// The executor's loader: the keys whose range depends on another or that are not plain numbers one
// by one, the plain numbers from executor_parameters.def (the yaml holds each key's meaning and
// default; nothing here repeats them).
#include "executor_settings.h"

#include "baxter_pivoting/ros/release_params.h"

#include <stdexcept>
#include <vector>

#include "baxter_pivoting/ros/params.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {
Eigen::VectorXd startPose(const ros::NodeHandle& nh, const std::string& side) {
  // Shared (config/robot.yaml: the planner computes the envelope from it too), one pose per side; a
  // launch may override it (e.g. the tilted-gripper test).
  const std::string name = "start_pose/" + side;
  std::vector<double> pose = requireParam<std::vector<double>>(nh, name);
  if (pose.size() != 7)
    throw ParameterError("parameter " + nh.resolveName(name) + " must list 7 joint angles (got " +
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
  s.stop_split = release.stop_split;
  s.base_frame = requireParam<std::string>(nh, "base_frame");
  s.pivot_frame = requireParam<std::string>(nh, "pivot_frame");
  s.tip_link = s.side + "_gripper";
  const GripperMappingParams mapping = loadGripperMappingParams(nh);
  s.gripper_mapping.closed_distance = mapping.closed_distance;
  s.gripper_mapping.open_distance = mapping.closed_distance + 100.0 * mapping.metres_per_percent;
  s.gripper_mapping = validated(nh, "gripper", s.gripper_mapping);
  s.grip_percent = loadGripPercent(nh);
  s.max_contact_loss = loadMaxContactLoss(nh);
  s.gripper_timing.latency = requireParamInRange(nh, "gripper/latency", 0.0, 2.0);
  s.gripper_timing.speed = requireParamInRange(nh, "gripper/speed", 1e-4, 10.0);
  s.start_pose = startPose(nh, s.side);

  // ---- Private (config/executor.yaml) ----
  s.default_tolerance = p.inRange("default_tolerance", 1e-4, 1.0);
  s.default_max_attempts = static_cast<unsigned>(p.intInRange("default_max_attempts", 1, 100));
  s.limits.min_target = p.inRange("limits/min_target", -3.2, 3.2);
  // The highest target is the top of the planner's grid (shared: config/tool.yaml), no copy of it.
  s.limits.max_target = requireParamInRange(nh, "grid/states/max", s.limits.min_target, 3.2);
  s.limits.max_tolerance = p.inRange("limits/max_tolerance", s.default_tolerance, 3.2);
  s.limits.max_attempts =
      static_cast<unsigned>(p.intInRange("limits/max_attempts", static_cast<int>(s.default_max_attempts), 1000));
  s.limits.configured_side = s.side;

  // Every line of executor_parameters.def, one {key, &field, min, max} row each.
  p.inRangeAll({
#define BAXTER_PIVOTING_EXECUTOR_PARAMETER(field, key, min, max) {key, &s.field, min, max},
#include "executor_parameters.def"
  });
  s.plan_method = p.require<std::string>("plan_method");
  s.vary_finger_distance = p.require<bool>("identification/vary_finger_distance");
  s.closest_if_unreachable = p.require<bool>("identification/closest_if_unreachable");
  s.moves_in_velocity_mode = p.require<bool>("moves_in_velocity_mode");
  s.measure_grasp = p.require<bool>("grasp/measure");
  if (!(s.grasp_min_force < s.grasp_max_force))
    throw ParameterError("parameter " + p.resolve("grasp/min_force") + " must be below " + p.resolve("grasp/max_force"));
  s.tool_d0 = requireParamInRange(nh, "tool/d0", 1e-4, 0.2);
  s.finger_sigma = loadFingerSigma(nh);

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
