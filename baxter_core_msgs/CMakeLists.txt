cmake_minimum_required(VERSION 3.10)
project(baxter_core_msgs)

find_package(catkin REQUIRED COMPONENTS geometry_msgs message_generation std_msgs)

# Only the messages the stack uses; definitions copied field for field from baxter_common 1.2.0
# (baxter_pivoting's test_baxter_message_md5 checks every md5 against the robot's).
add_message_files(FILES
  AssemblyState.msg
  DigitalIOState.msg
  EndEffectorCommand.msg
  EndEffectorProperties.msg
  EndEffectorState.msg
  EndpointState.msg
  JointCommand.msg)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)

catkin_package(CATKIN_DEPENDS geometry_msgs message_runtime std_msgs)
