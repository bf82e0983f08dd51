# Velocity envelope: the deliverable theta_dot_0 per tool angle and direction (its core sources and
# gtests are in the top-level lists, kinematics/), its bench and the planner's rostest with it.
pivot_add_bench(envelope bench/bench_envelope.cpp)

if(CATKIN_ENABLE_TESTING)
  # The planner node with the envelope enabled (config/robot.yaml) against the URDF.
  add_rostest(test/ros/planner_envelope.test DEPENDENCIES ${PROJECT_NAME}_planner)
endif()
