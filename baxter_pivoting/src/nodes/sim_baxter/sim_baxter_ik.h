// The simulated Baxter's IK service, /ExternalTools/<side>/PositionKinematicsNode/IKService
// (baxter_core_msgs/SolvePositionIK, as Rethink's ik_service_client.py calls it), answered from the
// simulator's own arm models by solvePositionIk (kinematics/position_ik.h): the robot's seed order
// and result codes. Poses in another frame than the kinematics' base are looked up in tf.
#pragma once

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <functional>
#include <string>
#include <vector>

#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/ros/baxter_msgs.h"

namespace baxter_pivoting {

class SimBaxterIk {
 public:
  /// One limb: its side (left | right) and a copy of its kinematics (base frame -> <side>_gripper).
  struct Limb {
    std::string side;
    ArmKinematics kinematics;
  };
  /// Limb k's joints now (chain order); the caller takes whatever lock guards them.
  using CurrentJoints = std::function<Eigen::VectorXd(std::size_t limb)>;

  /// Advertises one service per limb, served on a thread of its own: a long request (many poses,
  /// unknown frames) never delays the node's joint commands. `base_frame` is the kinematics' base (a
  /// pose's empty frame_id means it too).
  SimBaxterIk(ros::NodeHandle& nh, const std::string& base_frame, std::vector<Limb> limbs, CurrentJoints current);

 private:
  bool onSolve(std::size_t k, SolvePositionIK::Request& req, SolvePositionIK::Response& res);
  /// base_T_tip of one requested pose; false (and why) for a non-finite pose, a quaternion that
  /// cannot be normalised, or a frame tf does not know within kLookupTimeout.
  bool targetInBase(const geometry_msgs::PoseStamped& pose, Eigen::Isometry3d* base_T_tip, std::string* problem);

  std::string base_frame_;
  std::vector<Limb> limbs_;
  /// Every arm joint of either limb: a seed may name the other limb's too (a whole joint_states).
  std::vector<std::string> known_joints_;
  CurrentJoints current_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::CallbackQueue queue_;  ///< the services' own
  ros::NodeHandle nh_;        ///< the node's, on queue_
  std::vector<ros::ServiceServer> services_;
  ros::AsyncSpinner spinner_;  ///< last: stops before what its callbacks use goes
};

}  // namespace baxter_pivoting
