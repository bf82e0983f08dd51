// The release model's belief from the parameter server (ROS side only): config/tool.yaml release/*,
// read by the planner, the friction estimator and the executor through this one reader.
#pragma once

#include <ros/ros.h>

#include <stdexcept>
#include <string>

#include "baxter_pivoting/dynamics/release_model.h"
#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {

/// How the nodes model stage 2 (release/* under `nh`, the /pivot namespace).
struct ReleaseBelief {
  InertialCoupling coupling = InertialCoupling::kRigidBody;
  StopProfile stop;                  ///< fixed, or the fallback of stop_from_envelope
  bool stop_from_envelope = false;   ///< release/stop envelope: the envelope's deceleration per angle
  /// release/stop_split: the stop's push split as stage 1 made theta_dot_0 (the gripper's turn and
  /// the pivot point's motion along the tool, StopProfile's shares; from the envelope, and measured
  /// in each observation); false: the whole push across the tool.
  bool stop_split = true;
  /// release/ramp_slip: stage 1's ramp slips the tool in the closed grip where its inertial torque
  /// exceeds what the grip holds (StopProfile::ramp_acceleration, grip_distance); false: the grip
  /// taken to hold, as the paper does.
  bool ramp_slip = true;
};

/// gripper/grip_percent (config/robot.yaml): the position that grips the tool in stage 1.
inline double loadGripPercent(const ros::NodeHandle& nh) { return requireParamInRange(nh, "gripper/grip_percent", 0.0, 100.0); }

/// Throws ParameterError naming the bad key.
inline ReleaseBelief loadReleaseBelief(const ros::NodeHandle& nh) {
  ReleaseBelief b;
  try {
    b.coupling = parseInertialCoupling(requireParam<std::string>(nh, "release/coupling"),
                                       "parameter " + nh.resolveName("release/coupling"));
  } catch (const std::invalid_argument& e) {
    throw ParameterError(e.what());
  }
  const std::string stop = requireParam<std::string>(nh, "release/stop");
  const double deceleration = requireParamInRange(nh, "release/stop_deceleration", 1.0, 1e6);
  b.stop_split = requireParam<bool>(nh, "release/stop_split");
  // The fingers open to d* at the gripper's speed while the arm still cruises (the cruise's curve then
  // slips the tool: StopProfile::opening_speed); without the robot's parameters (config/robot.yaml:
  // a planner on its own) the tool is taken as held until the stop.
  const bool robot = nh.hasParam("gripper/speed");
  const double opening = robot ? requireParamInRange(nh, "gripper/speed", 1e-4, 10.0) : 0.0;
  b.ramp_slip = requireParam<bool>(nh, "release/ramp_slip");
  // Stage 1 grips the tool at gripper/grip_percent (config/robot.yaml's mapping); without the robot's
  // parameters, or without the envelope's ramp per angle, the grip is taken to hold.
  double grip = 0.0;
  if (b.ramp_slip && robot) {
    const GripperMappingParams mapping = loadGripperMappingParams(nh);
    grip = mapping.closed_distance + loadGripPercent(nh) * mapping.metres_per_percent;
  }
  if (stop == "instantaneous") {
    b.stop = StopProfile::instantaneous();
  } else if (stop == "fixed" || stop == "envelope") {
    b.stop = StopProfile::finite(deceleration, 0.0, 0.0, b.stop_split ? opening : 0.0).withRamp(0.0, grip);
    b.stop_from_envelope = stop == "envelope";
  } else {
    throw ParameterError("parameter " + nh.resolveName("release/stop") + " must be envelope, fixed or instantaneous (got \"" +
                         stop.substr(0, 40) + "\")");
  }
  return b;
}

}  // namespace baxter_pivoting
