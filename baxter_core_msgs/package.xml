<?xml version="1.0"?>
<package format="3">
  <name>baxter_core_msgs</name>
  <version>1.2.0</version>
  <description>
    The subset of Rethink Robotics' baxter_core_msgs (SDK 1.2.0) that baxter_pivoting and its
    simulated Baxter use, with the same package name, type names, fields and md5sums as the robot's,
    so that rostopic, rosbag, rqt and Rethink's baxter_interface see the types they expect.
    A workspace that already holds Rethink's own baxter_core_msgs should build that one instead:
    put an empty CATKIN_IGNORE file in this folder.
  </description>
  <maintainer email="maintainers@baxter-pivoting.dev">baxter_pivoting maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
