cmake_minimum_required(VERSION 3.10)
project(baxter_core_msgs)

find_package(catkin REQUIRED COMPONENTS geometry_msgs message_generation sensor_msgs std_msgs)

# Every message and service of Rethink's baxter_core_msgs 1.2.0, field for field (the definitions
# are the robot's), so that this package is a drop-in for Rethink's in either order on the path.
# baxter_pivoting's test_sim_message_md5 checks every md5 against the robot's.
add_message_files(FILES
  AnalogIOState.msg
  AnalogIOStates.msg
  AnalogOutputCommand.msg
  AssemblyState.msg
  AssemblyStates.msg
  CameraControl.msg
  CameraSettings.msg
  CollisionAvoidanceState.msg
  CollisionDetectionState.msg
  DigitalIOState.msg
  DigitalIOStates.msg
  DigitalOutputCommand.msg
  EndEffectorCommand.msg
  EndEffectorProperties.msg
  EndEffectorState.msg
  EndpointState.msg
  EndpointStates.msg
  HeadPanCommand.msg
  HeadState.msg
  JointCommand.msg
  NavigatorState.msg
  NavigatorStates.msg
  RobustControllerStatus.msg
  SEAJointState.msg
  URDFConfiguration.msg)
add_service_files(FILES
  CloseCamera.srv
  ListCameras.srv
  OpenCamera.srv
  SolvePositionIK.srv)
generate_messages(DEPENDENCIES geometry_msgs sensor_msgs std_msgs)

catkin_package(CATKIN_DEPENDS geometry_msgs message_runtime sensor_msgs std_msgs)
