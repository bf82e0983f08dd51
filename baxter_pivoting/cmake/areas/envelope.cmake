# Velocity envelope: the arm's rigid-body budget (joint accelerations from the URDF's efforts and
# inertials) and the deliverable theta_dot_0 per tool angle and direction, its gtests and its bench.
# The sources join the core library here (the planner and the executor use the envelope table), so
# that this area's build rules stay in this file.
target_sources(baxter_pivoting_core PRIVATE
  ${PROJECT_SOURCE_DIR}/src/core/kinematics/joint_acceleration_limits.cpp
  ${PROJECT_SOURCE_DIR}/src/core/kinematics/velocity_envelope.cpp)
pivot_add_bench(envelope bench/bench_envelope.cpp)

if(CATKIN_ENABLE_TESTING)
  foreach(test_path kinematics/test_joint_acceleration_limits kinematics/test_velocity_envelope)
    get_filename_component(test_name ${test_path} NAME)
    catkin_add_gtest(${PROJECT_NAME}_core_${test_name} test/core/${test_path}.cpp)
    # Debian's catkin links gtest without its main().
    target_link_libraries(${PROJECT_NAME}_core_${test_name} baxter_pivoting_core gtest_main)
  endforeach()
endif()

if(CATKIN_ENABLE_TESTING)
  # The planner node with the envelope enabled (config/robot.yaml) against the URDF.
  add_rostest(test/ros/planner_envelope.test DEPENDENCIES ${PROJECT_NAME}_planner)
endif()
