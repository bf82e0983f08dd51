// Which joints a URDF declares: the simulated Baxter publishes a finger joint only when
// /robot_description has it (Rethink's static baxter.urdf has none, and robot_state_publisher
// warns about joints it does not know).
#pragma once

#include <optional>
#include <set>
#include <string>

#include "baxter_pivoting/kinematics/arm_kinematics.h"

namespace baxter_pivoting {

/// Names of every joint in the URDF XML; throws std::invalid_argument when it does not parse.
std::set<std::string> urdfJointNames(const std::string& urdf_xml);

/// The position and velocity limits of one revolute or prismatic joint of the URDF XML; none when
/// the URDF has no such joint or it has no limits (fixed, continuous). Throws std::invalid_argument
/// when the URDF does not parse.
std::optional<JointLimits> urdfJointLimits(const std::string& urdf_xml, const std::string& joint);

}  // namespace baxter_pivoting
