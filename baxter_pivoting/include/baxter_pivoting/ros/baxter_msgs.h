// Baxter's own message types (package baxter_core_msgs, SDK 1.2), named inside baxter_pivoting.
// The stack ships the subset it uses (../baxter_core_msgs); a workspace holding Rethink's package
// builds that one instead, with the same type names and md5sums.
#pragma once

#include "baxter_core_msgs/AssemblyState.h"
#include "baxter_core_msgs/DigitalIOState.h"
#include "baxter_core_msgs/EndEffectorCommand.h"
#include "baxter_core_msgs/EndEffectorProperties.h"
#include "baxter_core_msgs/EndEffectorState.h"
#include "baxter_core_msgs/EndpointState.h"
#include "baxter_core_msgs/JointCommand.h"

namespace baxter_pivoting {
using baxter_core_msgs::AssemblyState;
using baxter_core_msgs::DigitalIOState;
using baxter_core_msgs::EndEffectorCommand;
using baxter_core_msgs::EndEffectorProperties;
using baxter_core_msgs::EndEffectorState;
using baxter_core_msgs::EndpointState;
using baxter_core_msgs::JointCommand;
}  // namespace baxter_pivoting
