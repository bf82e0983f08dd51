// The simulated Baxter's head, IO and navigators on the robot's topics (SDK 1.2), over the ROS-free
// SimHead and SimIo:
//  - /robot/head/head_state (HeadState, at the publish rate), command_head_pan (HeadPanCommand),
//    command_head_nod (std_msgs/Bool); head_pan in /robot/joint_states when the URDF has it;
//  - /robot/digital_io/<name>/state (DigitalIOState, latched) and /robot/digital_io_states, with
//    the lights set through /robot/digital_io/command (DigitalOutputCommand);
//  - /robot/analog_io/<name>/state (AnalogIOState, latched) and /robot/analog_io_states, the torso
//    fan set through /robot/analog_io/command (AnalogOutputCommand);
//  - /robot/navigators/<nav>_navigator/state (NavigatorState) and /robot/navigators/navigator_states;
//  - /pivot/sim/set_input (SetSimInput, simulator only): a test's press of a button, the cuff or
//    the wheel.
// IO states go out at the state rate and at once after every change. A command that cannot be
// taken (an input, an unknown name, a value out of range) is dropped with a throttled error.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>

#include <map>
#include <mutex>
#include <string>

#include "baxter_pivoting/SetSimInput.h"
#include "baxter_pivoting/ros/baxter_msgs.h"
#include "baxter_pivoting/sim/sim_head.h"
#include "baxter_pivoting/sim/sim_io.h"

namespace baxter_pivoting {

class SimBaxterPeripherals {
 public:
  /// `head` with the pan limits to use; `report_head_pan`: whether /robot/joint_states carries
  /// head_pan (the URDF has the joint). Throws std::invalid_argument on a bad head configuration.
  SimBaxterPeripherals(ros::NodeHandle& nh, const SimHeadConfig& head, bool report_head_pan);

  /// One physics step of length dt ending at `now` (s, monotonic).
  void step(double dt, double now, bool enabled);
  /// Adds head_pan to a joint-state message (when reported).
  void appendJointStates(sensor_msgs::JointState* js);
  /// The head's state: at the publish rate, as the robot's.
  void publishFast(const ros::Time& stamp);
  /// Every IO and navigator state: at the state rate.
  void publishSlow(const ros::Time& stamp);

 private:
  void onHeadPan(const HeadPanCommand::ConstPtr& msg);
  void onHeadNod(const std_msgs::Bool::ConstPtr& msg);
  void onDigitalCommand(const DigitalOutputCommand::ConstPtr& msg);
  void onAnalogCommand(const AnalogOutputCommand::ConstPtr& msg);
  bool onSetInput(SetSimInput::Request& req, SetSimInput::Response& res);
  /// Publishes every IO and navigator state; the caller holds mutex_.
  void publishIoLocked();

  std::mutex mutex_;
  SimHead head_;
  SimIo io_;
  bool report_head_pan_;
  double now_ = 0.0;  ///< the last step's time, for the commands that need one

  ros::Publisher head_state_pub_, digital_states_pub_, analog_states_pub_, navigator_states_pub_;
  std::map<std::string, ros::Publisher> digital_pubs_, analog_pubs_, navigator_pubs_;
  ros::Subscriber head_pan_sub_, head_nod_sub_, digital_command_sub_, analog_command_sub_;
  ros::ServiceServer set_input_srv_;
};

}  // namespace baxter_pivoting
