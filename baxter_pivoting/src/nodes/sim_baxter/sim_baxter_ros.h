// The simulated Baxter node: Baxter's own ROS interface (joint commands, joint/endpoint/gripper
// state, enable; the head, IO and navigators in sim_baxter_peripherals.h) over the ROS-free world
// physics_world.h (arms, grippers, tool; analytic or MuJoCo, world/physics), plus the
// simulator-only truth (/pivot/sim/true_angle, /pivot/sim/true_finger_distance, the sim_tool
// frame), its test hooks (/pivot/sim/set_tool_angle, /pivot/sim/regrasp) and the tag camera.
// The world's parameters are its own (config/sim.yaml world/*).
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
#include "baxter_pivoting/Regrasp.h"
#include "baxter_pivoting/SetToolAngle.h"
#include "baxter_pivoting/sim/physics_world.h"
#include "baxter_pivoting/sim/sim_world.h"
#include "sim_baxter_camera.h"
#include "sim_baxter_ik.h"
#include "sim_baxter_peripherals.h"
#include "sim_baxter_settings.h"

namespace baxter_pivoting {

class SimBaxterNode {
 public:
  /// Reads every parameter; throws ParameterError naming a missing, invalid or unknown one.
  SimBaxterNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~SimBaxterNode();
  /// Starts the physics and camera threads.
  void start();

 private:
  /// One arm's Baxter topics (its models live in world_->limb(k), same index).
  struct Limb {
    std::size_t index = 0;
    std::string side;               // left | right
    std::string finger_joint;       // l_gripper_l_finger_joint | r_gripper_l_finger_joint; empty when the URDF has none
    ros::Subscriber command_sub, timeout_sub, speed_sub, gripper_sub;
    ros::Subscriber suppress_gravity_sub;  // suppress_gravity_compensation (torque mode)
    ros::Publisher endpoint_pub, gripper_state_pub, gripper_properties_pub;
  };
  /// What the publishers need, copied under the lock.
  struct Snapshot {
    std::vector<Eigen::VectorXd> q, qd, effort;
    std::vector<Eigen::Matrix<double, 6, 1>> wrench;
    std::vector<double> gripper_position;
    double finger_distance = 0.0;  ///< m, the true separation at the tool
    ToolSnapshot tool;
  };

  /// Reads the shared parameters and builds the limbs' models into *limbs and the tool into *tool
  /// from the private settings `s`.
  void buildWorld(ros::NodeHandle& nh, const ros::NodeHandle& pnh, const SimBaxterSettings& s,
                  std::vector<SimLimb>* limbs, std::unique_ptr<SimTool>* tool);
  Eigen::Isometry3d lookUpPivot(ros::NodeHandle& nh, double timeout);
  void advertise(ros::NodeHandle& nh);
  void physicsLoop();
  void publishFast(const Snapshot& s, const ros::Time& stamp);
  void publishSlow(const ros::Time& stamp);
  CameraSnapshot cameraSnapshot();

  void onJointCommand(Limb* limb, const JointCommand::ConstPtr& msg);
  void onCommandTimeout(Limb* limb, const std_msgs::Float64::ConstPtr& msg);
  void onSpeedRatio(Limb* limb, const std_msgs::Float64::ConstPtr& msg);
  void onSuppressGravityCompensation(Limb* limb);
  void onGripperCommand(Limb* limb, const EndEffectorCommand::ConstPtr& msg);
  void onEnable(const std_msgs::Bool::ConstPtr& msg);
  void onReset(const std_msgs::Empty::ConstPtr&);
  void onStop(const std_msgs::Empty::ConstPtr&);
  void onPublishRate(const std_msgs::UInt16::ConstPtr& msg);
  bool onSetToolAngle(SetToolAngle::Request& req, SetToolAngle::Response& res);
  bool onRegrasp(Regrasp::Request& req, Regrasp::Response& res);

  // Settings
  double physics_rate_ = 1000.0, publish_rate_ = 100.0, state_rate_ = 20.0;
  std::string base_frame_, pivot_frame_, tool_side_;

  // World state, guarded by mutex_
  std::mutex mutex_;
  ros::Time state_stamp_;  ///< when the physics last stepped the world (its state's stamp)
  std::unique_ptr<PhysicsWorld> world_;  ///< SimWorld or MujocoWorld (world/physics)
  std::vector<Limb> limbs_;

  // ROS side
  ros::Publisher joint_state_pub_, robot_state_pub_, true_angle_pub_, true_finger_pub_;
  ros::Subscriber enable_sub_, reset_sub_, stop_sub_, publish_rate_sub_;
  ros::ServiceServer set_angle_srv_, regrasp_srv_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::unique_ptr<SimBaxterCamera> camera_;
  std::unique_ptr<SimBaxterPeripherals> peripherals_;  ///< head, IO, navigators: their own lock
  std::unique_ptr<SimBaxterIk> ik_;  ///< the IK service; reads the joints under mutex_

  std::atomic<int> publish_every_{10};  ///< physics steps per joint_states message
  std::atomic<bool> running_{false};
  std::thread physics_thread_;
};

}  // namespace baxter_pivoting
