<?xml version="1.0"?>
<package format="3">
  <name>baxter_pivoting</name>
  <version>0.1.0</version>
  <description>
    Three-stage open-loop pivoting (Cruciani and Smith) for a Baxter robot with its plain parallel
    gripper: a tool held between the fingers is reoriented to a target angle by stopping the arm
    abruptly and opening the fingers to a planned distance. Includes the pivot dynamics, a
    Q-learning and dynamic-programming planner, a Ceres friction estimator, an AprilTag angle node,
    an actionlib executor and a simulated Baxter that speaks Baxter's own ROS interface.
  </description>
  <maintainer email="maintainers@baxter-pivoting.dev">baxter_pivoting maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>baxter_core_msgs</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>cv_bridge</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>image_transport</depend>
  <depend>urdf</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>ceres-solver</depend>
  <depend>libopencv-dev</depend>
  <depend>apriltag</depend>
  <depend>urdfdom</depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
