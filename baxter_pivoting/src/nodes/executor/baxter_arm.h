// The executor's view of one Baxter arm and its electric gripper, on Baxter's own topics:
// joint states in (looked up by name), /robot/state, the gripper's state and properties (for its
// hardware id); joint commands (velocity or position mode) and gripper `go` commands out.
// Thread-safe: callbacks run on the spinner threads while the goal thread commands.
#pragma once

#include <ros/ros.h>

#include <Eigen/Dense>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "baxter_pivoting/execution/grasp_belief.h"
#include "baxter_pivoting/ros/baxter_msgs.h"
#include "sensor_msgs/JointState.h"

namespace baxter_pivoting {

class BaxterArm {
 public:
  /// `joint_names` in the kinematics' chain order; `side` is "left" or "right".
  /// `settle_time`: s the gripper must rest for one of takeGripperRests()'s samples.
  BaxterArm(ros::NodeHandle& nh, const std::string& side, const std::vector<std::string>& joint_names,
            double settle_time = 0.1);

  struct JointSnapshot {
    Eigen::VectorXd position, velocity;
    ros::Time stamp;  ///< when the last complete set of arm joints arrived (zero: never)
  };
  /// The latest arm joints, complete (every chain joint seen) or with a zero stamp.
  JointSnapshot joints() const;
  /// Seconds since the last complete joint state arrived (infinity when none has).
  double jointStateAge() const;

  /// Whether /robot/state has arrived and says enabled, without an error or e-stop.
  bool enabled(std::string* why) const;

  /// Gripper position in percent (NaN when no state has arrived) and whether it reported calibrated.
  double gripperPercent() const;
  bool gripperKnown() const;
  /// Whether a gripper state has arrived (calibration, acknowledgements and errors are read from it).
  bool gripperStateKnown() const;
  bool gripperCalibrated() const;
  /// The state's `ready` (ready for another command: not calibrating or moving) and `error` flags.
  bool gripperReady() const;
  bool gripperError() const;

  /// The gripper's rests since the last call: (position %, force %) averaged over each (GripperSettleWatch).
  std::vector<ContactSample> takeGripperRests();

  void commandVelocities(const Eigen::VectorXd& qdot);
  void commandPositions(const Eigen::VectorXd& q);
  /// `go` to a position in percent (clipped to [0, 100]).
  void gripperGo(double percent);
  /// Sends `calibrate`; returns the command's sequence number.
  uint32_t gripperCalibrate();
  /// Sends `reset` (clears the gripper's errors, as baxter_interface's Gripper.reset()).
  void gripperReset();
  /// Whether the gripper's state echoes our `command` with `sequence` (it handled it), as
  /// baxter_interface's acknowledgement test reads it: our sender, and that sequence or 0.
  bool gripperHandled(const std::string& command, uint32_t sequence) const;
  /// Whether the gripper's command topic has a subscriber: before that, a command is lost.
  bool gripperCommandConnected() const;
  /// `configure` the speed of position moves (percent of the maximum).
  void gripperConfigureVelocity(double percent);
  /// Position-mode speed ratio (0..1) for the return to the start pose.
  void setPositionSpeedRatio(double ratio);

  const std::vector<std::string>& jointNames() const { return names_; }

 private:
  /// The last gripper state's `flag` (calibrated, ready, error) is STATE_TRUE; false before any state.
  bool gripperFlag(std::uint8_t EndEffectorState::*flag) const;
  /// One JointCommand for every joint of the chain, in chain order.
  void publishCommand(int mode, const Eigen::VectorXd& values);
  void onJointStates(const sensor_msgs::JointState::ConstPtr& msg);
  void onRobotState(const AssemblyState::ConstPtr& msg);
  void onGripperState(const EndEffectorState::ConstPtr& msg);
  void onGripperProperties(const EndEffectorProperties::ConstPtr& msg);
  static std::string senderFor(const std::string& command);
  /// Returns the command's sequence number.
  uint32_t sendGripper(const std::string& command, const std::string& args);

  std::vector<std::string> names_;
  ros::Subscriber joint_sub_, state_sub_, gripper_state_sub_, gripper_props_sub_;
  ros::Publisher joint_pub_, gripper_pub_, speed_ratio_pub_;

  mutable std::mutex mutex_;
  Eigen::VectorXd position_, velocity_;
  std::vector<bool> seen_;
  ros::Time joints_stamp_;
  bool have_robot_state_ = false;
  AssemblyState robot_state_;
  bool have_gripper_state_ = false;
  EndEffectorState gripper_state_;
  bool have_gripper_id_ = false;
  uint32_t gripper_id_ = 0;
  uint32_t gripper_sequence_ = 0;
  GripperSettleWatch settle_watch_;   ///< in % of the gripper's position
  std::vector<ContactSample> rests_;  ///< distance in % until the caller maps it
};

}  // namespace baxter_pivoting
