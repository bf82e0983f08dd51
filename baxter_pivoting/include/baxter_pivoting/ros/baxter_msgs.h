// Baxter's own message types (package baxter_core_msgs, SDK 1.2), named inside baxter_pivoting.
// The stack ships all of SDK 1.2's definitions (../baxter_core_msgs), with the robot's type names
// and md5sums, so either that package or Rethink's may come first on the path.
#pragma once

#include "baxter_core_msgs/AnalogIOState.h"
#include "baxter_core_msgs/AnalogIOStates.h"
#include "baxter_core_msgs/AnalogOutputCommand.h"
#include "baxter_core_msgs/AssemblyState.h"
#include "baxter_core_msgs/DigitalIOState.h"
#include "baxter_core_msgs/DigitalIOStates.h"
#include "baxter_core_msgs/DigitalOutputCommand.h"
#include "baxter_core_msgs/EndEffectorCommand.h"
#include "baxter_core_msgs/EndEffectorProperties.h"
#include "baxter_core_msgs/EndEffectorState.h"
#include "baxter_core_msgs/EndpointState.h"
#include "baxter_core_msgs/HeadPanCommand.h"
#include "baxter_core_msgs/HeadState.h"
#include "baxter_core_msgs/JointCommand.h"
#include "baxter_core_msgs/NavigatorState.h"
#include "baxter_core_msgs/NavigatorStates.h"
#include "baxter_core_msgs/SolvePositionIK.h"

namespace baxter_pivoting {
using baxter_core_msgs::AnalogIOState;
using baxter_core_msgs::AnalogIOStates;
using baxter_core_msgs::AnalogOutputCommand;
using baxter_core_msgs::AssemblyState;
using baxter_core_msgs::DigitalIOState;
using baxter_core_msgs::DigitalIOStates;
using baxter_core_msgs::DigitalOutputCommand;
using baxter_core_msgs::EndEffectorCommand;
using baxter_core_msgs::EndEffectorProperties;
using baxter_core_msgs::EndEffectorState;
using baxter_core_msgs::EndpointState;
using baxter_core_msgs::HeadPanCommand;
using baxter_core_msgs::HeadState;
using baxter_core_msgs::JointCommand;
using baxter_core_msgs::NavigatorState;
using baxter_core_msgs::NavigatorStates;
using baxter_core_msgs::SolvePositionIK;
}  // namespace baxter_pivoting
