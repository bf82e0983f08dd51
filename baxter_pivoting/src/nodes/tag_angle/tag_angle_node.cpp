// Node `tag_angle`: the tool's angle from an AprilTag on it (the node's ROS API is described in
// tag_angle_ros.h).
#include <ros/ros.h>

#include "tag_angle_config.h"
#include "tag_angle_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "tag_angle");
  ros::NodeHandle nh, pnh("~");
  try {
    baxter_pivoting::ParamReader private_params(pnh);
    const baxter_pivoting::TagAngleNodeConfig config = baxter_pivoting::loadTagAngleConfig(private_params, nh);
    // A private key nothing read is a typo or a stale setting: refuse it rather than run without it.
    private_params.refuseUnknownKeys();
    baxter_pivoting::TagAngleRos node(nh, pnh, config);
    ros::spin();
  } catch (const baxter_pivoting::ParameterError& e) {
    ROS_FATAL("tag_angle: %s", e.what());
    return 1;
  }
  return 0;
}
