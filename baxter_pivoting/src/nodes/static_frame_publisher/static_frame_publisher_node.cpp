// static_frame_publisher x y z qx qy qz qw parent child: latches one static transform on
// /tf_static, like tf2_ros's static_transform_publisher, which Debian 12 does not package (only its
// library). launch/pivot_frames.launch uses it for the gripper -> pivot frame.
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  ros::init(argc, argv, "static_frame_publisher", ros::init_options::AnonymousName);
  ros::NodeHandle nh;  // starts the node (and ros::Time) before the transform is stamped
  std::vector<std::string> args;
  ros::removeROSArgs(argc, argv, args);
  if (args.size() != 10) {
    ROS_FATAL("usage: static_frame_publisher x y z qx qy qz qw parent_frame child_frame (got %zu arguments)",
              args.size() - 1);
    return 1;
  }
  double v[7];
  for (int i = 0; i < 7; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(args[i + 1].c_str(), &end);
    if (end == args[i + 1].c_str() || *end != '\0' || !std::isfinite(v[i])) {
      ROS_FATAL("static_frame_publisher: argument %d ('%s') is not a finite number", i + 1, args[i + 1].c_str());
      return 1;
    }
  }
  const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (std::abs(norm - 1.0) > 1e-3) {
    ROS_FATAL("static_frame_publisher: the quaternion (%g %g %g %g) is not a unit quaternion", v[3], v[4], v[5], v[6]);
    return 1;
  }
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = args[8];
  t.child_frame_id = args[9];
  t.transform.translation.x = v[0];
  t.transform.translation.y = v[1];
  t.transform.translation.z = v[2];
  t.transform.rotation.x = v[3] / norm;
  t.transform.rotation.y = v[4] / norm;
  t.transform.rotation.z = v[5] / norm;
  t.transform.rotation.w = v[6] / norm;
  tf2_ros::StaticTransformBroadcaster broadcaster;
  broadcaster.sendTransform(t);
  ros::spin();
  return 0;
}
