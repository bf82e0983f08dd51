// The velocity envelope from the parameter server (ROS side only): the one reader the planner and
// the executor share, so that both use the same table for the configured arm, start pose and tool.
//
// Reads, under `nh` (the /pivot namespace): side, base_frame, tool/{mass,radius,inertia}, release/coupling,
// grid/states/max (config/tool.yaml), joint_acceleration_limits and envelope/* (config/robot.yaml), and
// /robot_description. The start
// pose is the caller's (both read the shared start_pose/<side>).
#pragma once

#include <ros/ros.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/envelope_computation.h"
#include "baxter_pivoting/kinematics/stage1_law.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"
#include "baxter_pivoting/ros/params.h"
#include "baxter_pivoting/ros/release_params.h"

namespace baxter_pivoting {

/// Whether the configuration asks for an envelope: envelope/enabled, when config/robot.yaml is loaded
/// (without it, the planner on its own has only its velocity grid).
inline bool envelopeEnabled(const ros::NodeHandle& nh) {
  return nh.hasParam("envelope") && requireParam<bool>(nh, "envelope/enabled");
}

/// envelope/law: "eq7" | "fixed_twist".
inline Stage1Law loadStage1Law(const ros::NodeHandle& nh) {
  const std::string law = requireParam<std::string>(nh, "envelope/law");
  if (law == "eq7") return Stage1Law::kEq7;
  if (law == "fixed_twist") return Stage1Law::kFixedTwist;
  throw ParameterError("parameter " + nh.resolveName("envelope/law") + " must be \"eq7\" or \"fixed_twist\" (got \"" + law +
                       "\")");
}

/// The stage-1 set-up for `start_pose` (rad, chain order) from the parameters above; with `radius`
/// (m, a measured grasp), that r instead of tool/radius.
inline Stage1Setup loadStage1Setup(const ros::NodeHandle& nh, const std::vector<double>& start_pose,
                                   double radius = 0.0) {
  Stage1Setup s;
  s.start_pose = Eigen::Map<const Eigen::VectorXd>(start_pose.data(), static_cast<Eigen::Index>(start_pose.size()));
  const std::vector<double> p = requireParam<std::vector<double>>(nh, "envelope/pivot_offset/position");
  const std::vector<double> o = requireParam<std::vector<double>>(nh, "envelope/pivot_offset/orientation");
  if (p.size() != 3 || o.size() != 4)
    throw ParameterError("parameter " + nh.resolveName("envelope/pivot_offset") + " needs position [x, y, z] and orientation [x, y, z, w]");
  s.tip_T_pivot = Eigen::Isometry3d::Identity();
  s.tip_T_pivot.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  s.tip_T_pivot.linear() = Eigen::Quaterniond(o[3], o[0], o[1], o[2]).normalized().toRotationMatrix();
  s.tool_radius = radius > 0.0 ? radius : requireParam<double>(nh, "tool/radius");
  s.tool_mass = requireParam<double>(nh, "tool/mass");
  s.tool_inertia = requireParam<double>(nh, "tool/inertia");
  s.coupling = loadReleaseBelief(nh).coupling;  // the lever the law divides the pivot's speed by
  Stage1Settings& st = s.stage1;
  st.law = loadStage1Law(nh);
  st.rotation_fraction = requireParamInRange(nh, "envelope/rotation_fraction", 0.0, 1.0);
  st.damping = requireParamInRange(nh, "envelope/damping", 0.0, 1.0);
  st.horizon = requireParamInRange(nh, "envelope/horizon", 0.0, 10.0);
  st.cruise_time = requireParamInRange(nh, "envelope/cruise_time", 0.0, 10.0);
  st.max_distance = requireParamInRange(nh, "envelope/max_distance", 1e-3, 10.0);
  st.max_grip_torque = requireParamInRange(nh, "envelope/max_grip_torque", 1e-6, 100.0);
  st.max_stop_time = requireParamInRange(nh, "envelope/max_stop_time", 1e-4, 10.0);
  st.joint_accelerations = requireParam<std::vector<double>>(nh, "joint_acceleration_limits");
  return s;
}

/// The envelope over the angles envelope/angles/{min,step} up to grid/states/max, the planner's
/// grid's top (rad), for the configured arm and
/// tool (with `radius` > 0: a measured grasp's r), or an empty one when !envelopeEnabled(nh). Throws
/// ParameterError naming the problem.
inline VelocityEnvelope loadVelocityEnvelope(const ros::NodeHandle& nh, const std::vector<double>& start_pose,
                                             double radius = 0.0) {
  if (!envelopeEnabled(nh)) return VelocityEnvelope();
  std::string urdf;
  if (!ros::param::get("/robot_description", urdf))
    throw ParameterError("envelope/enabled is true but /robot_description is not set");
  const std::string side = requireParam<std::string>(nh, "side");
  const std::string base = requireParam<std::string>(nh, "base_frame");
  const double lo = requireParam<double>(nh, "envelope/angles/min"), hi = requireParam<double>(nh, "grid/states/max"),
               step = requireParam<double>(nh, "envelope/angles/step");
  if (!(step > 0.0) || !(hi >= lo) || (hi - lo) / step > 1000.0)
    throw ParameterError("parameter " + nh.resolveName("envelope/angles") + " needs min <= max and 0 < step, at most 1000 steps");
  std::vector<double> angles;
  for (int i = 0; lo + i * step <= hi + 1e-9; ++i) angles.push_back(lo + i * step);
  const double cap = requireParamInRange(nh, "envelope/max_velocity", 0.1, 100.0);
  const double margin = requireParamInRange(nh, "envelope/margin", 0.0, 0.5);
  const double travel_margin = requireParamInRange(nh, "envelope/travel_margin", 0.0, 0.5);
  try {
    const ArmKinematics arm = ArmKinematics::fromUrdf(urdf, base, side + "_gripper");
    // A margin on the pivot point's travel too, for the table only (the executor checks the real
    // motion against the full envelope/max_distance): from the arm's real pose a downward plan 3 %
    // below a travel-bound limit travelled 0.427 m against 0.4, and with 3 % less travel 0.4015.
    Stage1Setup setup = loadStage1Setup(nh, start_pose, radius);
    setup.stage1.max_distance *= 1.0 - travel_margin;
    VelocityEnvelope envelope = computeVelocityEnvelope(arm, setup, angles, cap);
    envelope.scaleLimits(1.0 - margin);
    if (!loadReleaseBelief(nh).stop_split) envelope.clearStopShares();
    return envelope;
  } catch (const std::invalid_argument& e) {
    throw ParameterError(std::string("the velocity envelope (parameters under ") + nh.resolveName("envelope") + "): " + e.what());
  }
}

}  // namespace baxter_pivoting
