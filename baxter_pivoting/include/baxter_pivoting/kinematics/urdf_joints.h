// Which joints a URDF declares: the simulated Baxter publishes a finger joint only when
// /robot_description has it (Rethink's static baxter.urdf has none, and robot_state_publisher
// warns about joints it does not know).
#pragma once

#include <set>
#include <string>

namespace baxter_pivoting {

/// Names of every joint in the URDF XML; throws std::invalid_argument when it does not parse.
std::set<std::string> urdfJointNames(const std::string& urdf_xml);

}  // namespace baxter_pivoting
