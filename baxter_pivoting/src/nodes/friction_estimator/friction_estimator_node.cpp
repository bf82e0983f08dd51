// Node `friction_estimator`: refits the pivot friction (mu, xi) after every observed attempt
// (the node's ROS API is described in friction_estimator_ros.h).
#include <ros/ros.h>

#include <stdexcept>

#include "baxter_pivoting/ros/params.h"
#include "friction_estimator_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "friction_estimator");
  // Outlives the try block: when the last NodeHandle dies, roscpp shuts down and rosconsole with
  // it, so a ROS_FATAL in the catch below would print nothing if the node's handles were the last.
  ros::NodeHandle nh;
  try {
    baxter_pivoting::FrictionEstimatorRos node{nh, ros::NodeHandle("~")};
    ros::spin();
  } catch (const baxter_pivoting::ParameterError& e) {
    ROS_FATAL_STREAM("friction_estimator: " << e.what());
    return 1;
  } catch (const std::invalid_argument& e) {
    ROS_FATAL_STREAM("friction_estimator: invalid configuration: " << e.what());
    return 1;
  }
  return 0;
}
