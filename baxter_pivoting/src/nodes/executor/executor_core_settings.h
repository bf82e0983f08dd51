// ExecutorSettings (the node's parameters) into the settings of the core pieces the node runs: the
// pivot session, stages 1-3 and the joint moves, and the velocity envelope the executor needs.
#pragma once

#include <ros/ros.h>

#include <vector>

#include "baxter_pivoting/execution/arm_motions.h"
#include "baxter_pivoting/execution/pivot_session.h"
#include "baxter_pivoting/execution/pivot_stages.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"
#include "executor_settings.h"

namespace baxter_pivoting {

/// start_pose as a std::vector (chain order).
std::vector<double> startPose(const ExecutorSettings& s);
/// Throws ParameterError when /pivot/envelope/enabled is false: the executor drives stage 1 by the
/// envelope's law (the table itself is the planner's, /pivot/velocity_envelope).
void requireEnvelope(const ros::NodeHandle& nh);
PivotSessionSettings sessionSettings(const ExecutorSettings& s, const VelocityEnvelope& envelope);
ArmMotionSettings armMotionSettings(const ExecutorSettings& s);
PivotStagesSettings stagesSettings(const ExecutorSettings& s);

}  // namespace baxter_pivoting
