// Node `pivot_markers`: the tool, the goal region, the planned landing and the friction estimate
// as rviz markers on /pivot/markers (see pivot_markers_ros.h).
#include <ros/ros.h>

#include "baxter_pivoting/ros/params.h"
#include "pivot_markers_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "pivot_markers");
  ros::NodeHandle nh, pnh("~");
  try {
    baxter_pivoting::PivotMarkers node(nh, pnh);
    ros::spin();
  } catch (const baxter_pivoting::ParameterError& e) {
    ROS_FATAL("pivot_markers: %s", e.what());
    return 1;
  }
  return 0;
}
