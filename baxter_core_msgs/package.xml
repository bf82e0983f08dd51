<?xml version="1.0"?>
<package format="3">
  <name>baxter_core_msgs</name>
  <version>1.2.0</version>
  <description>
    Rethink Robotics' baxter_core_msgs (SDK 1.2.0): all 25 messages and 4 services, with the same
    package name, type names, fields and md5sums as the robot's, so that rostopic, rosbag, rqt and
    Rethink's baxter_interface see the types they expect, whichever of this package and Rethink's
    comes first on the path.
  </description>
  <maintainer email="maintainers@baxter-pivoting.dev">baxter_pivoting maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
