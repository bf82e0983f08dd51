// sim_baxter: the simulated Baxter on Baxter's own ROS interface (see docs/sim_baxter.md).
#include <ros/ros.h>

#include "baxter_pivoting/ros/params.h"
#include "sim_baxter_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_baxter");
  ros::NodeHandle nh, pnh("~");
  // Callbacks on their own threads: the physics and camera loops run beside them.
  ros::AsyncSpinner spinner(2);
  spinner.start();
  try {
    baxter_pivoting::SimBaxterNode node(nh, pnh);
    node.start();
    ROS_INFO("sim_baxter: running");
    ros::waitForShutdown();
  } catch (const baxter_pivoting::ParameterError& e) {
    ROS_FATAL("sim_baxter: %s", e.what());
    return 1;
  }
  return 0;
}
