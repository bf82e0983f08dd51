// The simulated Baxter node: Baxter's own ROS interface (joint commands, joint/endpoint/gripper
// state, enable) over the ROS-free models sim_arm.h, sim_gripper.h and sim_tool.h, plus the
// simulator-only truth (/pivot/sim/true_angle, the sim_tool frame) and the tag camera.
#pragma once

#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Empty.h>
#include <std_msgs/Float64.h>
#include <std_msgs/UInt16.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "baxter_pivoting/ros/baxter_msgs.h"
#include "baxter_pivoting/SetToolAngle.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/sim/sim_arm.h"
#include "baxter_pivoting/sim/sim_gripper.h"
#include "baxter_pivoting/sim/sim_tool.h"
#include "sim_baxter_camera.h"

namespace baxter_pivoting {

class SimBaxterNode {
 public:
  /// Reads every parameter; throws ParameterError naming a missing or invalid one.
  SimBaxterNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~SimBaxterNode();
  /// Starts the physics and camera threads.
  void start();

 private:
  /// One arm with its gripper and Baxter topics.
  struct Limb {
    std::string side;               // left | right
    std::string finger_joint;       // l_gripper_l_finger_joint | r_gripper_l_finger_joint
    std::unique_ptr<ArmKinematics> kinematics;
    std::unique_ptr<SimArm> arm;
    std::unique_ptr<SimGripper> gripper;
    std::string last_command, last_sender;  // gripper command echo
    std::uint32_t last_sequence = 0;
    ros::Subscriber command_sub, timeout_sub, speed_sub, gripper_sub;
    ros::Publisher endpoint_pub, gripper_state_pub, gripper_properties_pub;
  };
  /// What the publishers need, copied under the lock.
  struct Snapshot {
    std::vector<Eigen::VectorXd> q, qd;
    std::vector<double> gripper_position;
    double theta = 0.0, omega = 0.0;
  };

  void readParameters(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  void lookUpPivot(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  void advertise(ros::NodeHandle& nh);
  void physicsLoop();
  void stepPhysics(double dt, double now);
  void publishFast(const Snapshot& s, const ros::Time& stamp);
  void publishSlow(const ros::Time& stamp);
  CameraSnapshot cameraSnapshot();

  void onJointCommand(Limb* limb, const JointCommand::ConstPtr& msg);
  void onCommandTimeout(Limb* limb, const std_msgs::Float64::ConstPtr& msg);
  void onSpeedRatio(Limb* limb, const std_msgs::Float64::ConstPtr& msg);
  void onGripperCommand(Limb* limb, const EndEffectorCommand::ConstPtr& msg);
  void onEnable(const std_msgs::Bool::ConstPtr& msg);
  void onReset(const std_msgs::Empty::ConstPtr&);
  void onStop(const std_msgs::Empty::ConstPtr&);
  void onPublishRate(const std_msgs::UInt16::ConstPtr& msg);
  bool onSetToolAngle(SetToolAngle::Request& req, SetToolAngle::Response& res);

  // Settings
  double physics_rate_ = 1000.0, publish_rate_ = 100.0, state_rate_ = 20.0;
  std::string base_frame_, pivot_frame_, tool_side_;
  ToolParameters tool_params_;

  // World state, guarded by mutex_
  std::mutex mutex_;
  std::vector<Limb> limbs_;
  std::size_t tool_limb_ = 0;
  std::unique_ptr<SimTool> tool_;
  PivotMotionTracker tracker_;
  Eigen::Isometry3d gripper_T_pivot_ = Eigen::Isometry3d::Identity();
  bool enabled_ = true, stopped_ = false;

  // ROS side
  ros::Publisher joint_state_pub_, robot_state_pub_, true_angle_pub_;
  ros::Subscriber enable_sub_, reset_sub_, stop_sub_, publish_rate_sub_;
  ros::ServiceServer set_angle_srv_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::unique_ptr<SimBaxterCamera> camera_;

  std::atomic<int> publish_every_{10};  ///< physics steps per joint_states message
  std::atomic<bool> running_{false};
  std::thread physics_thread_;
};

}  // namespace baxter_pivoting
