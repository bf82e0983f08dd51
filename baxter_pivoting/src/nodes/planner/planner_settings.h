// The planner's private parameters (config/planner.yaml) -> PlannerConfig, read through a
// ParamReader so that the node can refuse keys it does not read and a test can check the yaml
// against the loader (test/ros/planner_node_params.test).
#pragma once

#include "baxter_pivoting/planner/pivot_planner.h"
#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {

/// Reads every key of config/planner.yaml (all required: the yaml holds the defaults) and, under
/// `shared` (/pivot), the grids grid/{states,velocities} and the grip {finger_sigma,max_contact_loss}; throws ParameterError naming a missing
/// or out-of-range one. The grids, the Q-learning, noise and gravity settings are range-checked by
/// PlannerConfig::validate when the planner is built.
PlannerConfig loadPlannerConfig(const ros::NodeHandle& shared, ParamReader& p);

}  // namespace baxter_pivoting
