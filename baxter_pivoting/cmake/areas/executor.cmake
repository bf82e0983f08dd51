# Executor: node `executor` (the /pivot/pivot action server), the client and plotting scripts, the
# executor's own rostest, the end-to-end rostests on the simulated Baxter.
pivot_add_node(executor
  src/nodes/executor/executor_node.cpp
  src/nodes/executor/baxter_arm.cpp
  src/nodes/executor/executor_settings.cpp
  src/nodes/executor/executor_core_settings.cpp
  src/nodes/executor/executor_grasp.cpp
  src/nodes/executor/executor_ros.cpp
  src/nodes/executor/executor_robot.cpp
  src/nodes/executor/executor_reach.cpp
  src/nodes/executor/executor_reconfigure.cpp)

catkin_install_python(PROGRAMS scripts/pivot_client scripts/plot_attempts
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The executor alone against a scripted robot: rejections, aborts, bad parameters.
  add_rostest(test/ros/executor_node.test DEPENDENCIES ${PROJECT_NAME}_executor)
  # Its dynamic_reconfigure servers on the same scripted robot: reported, clamped, applied per goal.
  add_rostest(test/ros/executor_reconfigure.test DEPENDENCIES ${PROJECT_NAME}_executor)
  # config/executor.yaml against the loader: every key read, every key read there.
  pivot_add_params_test(executor src/nodes/executor/executor_settings.cpp)
  # scripts/plot_attempts on a made-up attempt CSV (no other node).
  add_rostest(test/ros/plot_attempts.test)
  # End to end: every node of the package on the simulated Baxter.
  pivot_add_e2e_rostest(
    e2e_camera_fault e2e_downward e2e_fig9 e2e_fig9_repeat e2e_gravity e2e_known_friction e2e_light_tool e2e_low_friction
    e2e_multi_step
    e2e_one_step
    e2e_reach e2e_reach_limits e2e_reach_mismatch e2e_reach_tilted e2e_reach_velocity_moves e2e_safety e2e_startup_race
    e2e_world_mismatch e2e_grasp_radial e2e_grasp_tag_at_pivot)
endif()

if(CATKIN_ENABLE_TESTING)
  # Every core header with every generated header in one translation unit: a name clash fails to build.
  catkin_add_gtest(${PROJECT_NAME}_test_header_names test/ros/test_header_names.cpp)
  target_link_libraries(${PROJECT_NAME}_test_header_names ${PROJECT_NAME}_core ${catkin_LIBRARIES} gtest_main)
  add_dependencies(${PROJECT_NAME}_test_header_names ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
  # The core's field-by-name copies against the real generated messages.
  catkin_add_gtest(${PROJECT_NAME}_test_message_copies test/ros/test_message_copies.cpp)
  target_link_libraries(${PROJECT_NAME}_test_message_copies ${PROJECT_NAME}_core ${catkin_LIBRARIES} gtest_main)
  add_dependencies(${PROJECT_NAME}_test_message_copies ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
endif()
