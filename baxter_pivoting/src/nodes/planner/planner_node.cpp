// Node `planner`: answers /pivot/plan (baxter_pivoting/PlanPivot) with the pivot action for a
// current and target angle, re-planning with every friction estimate on /pivot/friction.
#include <ros/ros.h>

#include "baxter_pivoting/ros/params.h"
#include "planner_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner");
  ros::NodeHandle nh, pnh("~");
  try {
    baxter_pivoting::PlannerRos node(nh, pnh);
    ros::spin();
  } catch (const baxter_pivoting::ParameterError& e) {
    ROS_FATAL("planner: %s", e.what());
    return 1;
  }
  return 0;
}
