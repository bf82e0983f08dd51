// pivot_frame_publisher: latches the pivot frame on /tf_static as a child of <side>_hand, placed
// by the finger geometry of /pivot/gripper (config/gripper.yaml, kinematics/finger_geometry.h), so
// that it sits at the finger contact point whatever URDF /robot_description holds (Rethink's
// static baxter.urdf has no fingers; ours has extended ones). Exits 1 naming a bad parameter.
//   parameters: ~side (left | right), ~pivot_frame, /pivot/gripper/{finger_type, finger_length,
//               gripper_base, finger_base, contact_depth}
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <stdexcept>
#include <string>

#include "baxter_pivoting/kinematics/finger_geometry.h"
#include "baxter_pivoting/ros/params.h"

namespace {

baxter_pivoting::FingerGeometry loadFingerGeometry(const ros::NodeHandle& nh) {
  using baxter_pivoting::requireParam;
  baxter_pivoting::FingerGeometry g;
  g.finger_type = requireParam<std::string>(nh, "gripper/finger_type");
  g.finger_length = requireParam<double>(nh, "gripper/finger_length");
  g.gripper_base = requireParam<double>(nh, "gripper/gripper_base");
  g.finger_base = requireParam<double>(nh, "gripper/finger_base");
  g.contact_depth = requireParam<double>(nh, "gripper/contact_depth");
  return baxter_pivoting::validated(nh, "gripper", g);
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "pivot_frame_publisher");
  ros::NodeHandle pivot("/pivot"), pnh("~");
  try {
    const std::string side = baxter_pivoting::requireParam<std::string>(pnh, "side");
    if (side != "left" && side != "right")
      throw baxter_pivoting::ParameterError("parameter " + pnh.resolveName("side") + " must be left or right (got " +
                                            side + ")");
    const std::string frame = baxter_pivoting::requireParam<std::string>(pnh, "pivot_frame");
    if (frame.empty()) throw baxter_pivoting::ParameterError("parameter " + pnh.resolveName("pivot_frame") + " is empty");
    const baxter_pivoting::FingerGeometry g = loadFingerGeometry(pivot);
    geometry_msgs::TransformStamped t = tf2::eigenToTransform(baxter_pivoting::handTPivot(g));
    t.header.stamp = ros::Time::now();
    t.header.frame_id = side + "_hand";
    t.child_frame_id = frame;
    tf2_ros::StaticTransformBroadcaster broadcaster;
    broadcaster.sendTransform(t);
    ROS_INFO("pivot_frame_publisher: %s -> %s at %.4f m (%s fingers, %.4f m)", t.header.frame_id.c_str(),
             frame.c_str(), t.transform.translation.z, g.finger_type.c_str(), g.finger_length);
    ros::spin();
  } catch (const baxter_pivoting::ParameterError& e) {
    ROS_FATAL("pivot_frame_publisher: %s", e.what());
    return 1;
  }
  return 0;
}
