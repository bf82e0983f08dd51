// ExecutorSettings (the node's parameters) into the settings of the core pieces the node runs.
#include "executor_core_settings.h"

#include "baxter_pivoting/ros/envelope_params.h"
#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {

std::vector<double> startPose(const ExecutorSettings& s) {
  return std::vector<double>(s.start_pose.data(), s.start_pose.data() + s.start_pose.size());
}

ArmMotionSettings armMotionSettings(const ExecutorSettings& s) {
  ArmMotionSettings out;
  out.command_rate = s.command_rate;
  out.arrived_tolerance = s.start_pose_tolerance;
  out.max_duration = s.timeouts.reset;
  out.position_speed_ratio = s.position_speed_ratio;
  out.velocity_mode = s.moves_in_velocity_mode;
  out.grip_percent = s.grip_percent;
  out.gripper = s.gripper_mapping;
  out.gripper_timing = s.gripper_timing;
  return out;
}

PivotStagesSettings stagesSettings(const ExecutorSettings& s) {
  PivotStagesSettings out;
  out.command_rate = s.command_rate;
  out.late_step = s.late_step;
  out.min_twist_scale = s.min_twist_scale;
  out.release_sync_offset = s.release_sync_offset;
  out.stop_hold_time = s.stop_hold_time;
  out.settle = s.timeouts.settle;
  out.coupling_length = s.coupling_length;
  out.stop_deceleration = s.stop_deceleration;
  out.stop_from_envelope = s.stop_from_envelope;
  out.stop_split = s.stop_split;
  return out;
}

void requireEnvelope(const ros::NodeHandle& nh) {
  if (!envelopeEnabled(nh))
    throw ParameterError("parameter " + nh.resolveName("envelope/enabled") +
                         " must be true: the executor drives stage 1 by the envelope's law");
}

PivotSessionSettings sessionSettings(const ExecutorSettings& s, const VelocityEnvelope& envelope) {
  PivotSessionSettings out;
  out.min_target = s.limits.min_target;
  out.plan_method = s.plan_method;
  out.vary_finger_distance = s.vary_finger_distance;
  out.closest_if_unreachable = s.closest_if_unreachable;
  out.max_probability_loss = s.max_probability_loss;
  out.max_contact_loss = s.max_contact_loss;
  out.gripper = s.gripper_mapping;
  out.envelope = envelope;
  out.reach_correct_position = s.reach_correct_position;
  out.reach_correct_orientation = s.reach_correct_orientation;
  out.reach_position_tolerance = s.reach_position_tolerance;
  out.reach_orientation_tolerance = s.reach_orientation_tolerance;
  GraspBeliefConfig& g = out.grasp;
  g.radius = s.tool_radius;
  g.d0 = s.tool_d0;
  g.max_radius_sigma = s.grasp_max_radius_sigma;
  g.max_d0_sigma = s.grasp_max_d0_sigma;
  g.disagreement = s.grasp_disagreement;
  g.regrasp = s.grasp_regrasp;
  g.radius_hold = s.grasp_radius_hold;
  g.min_force = s.grasp_min_force;
  g.max_force = s.grasp_max_force;
  g.finger_sigma = s.finger_sigma;
  out.measure_grasp = s.measure_grasp;
  return out;
}

}  // namespace baxter_pivoting
