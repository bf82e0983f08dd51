# Simulated Baxter (issue 5): the sim_baxter node, its rostests and benches.
#
if(CATKIN_ENABLE_TESTING)
  # md5sums of the Baxter-compatible messages (needs the generated headers, so not a core test).
  catkin_add_gtest(${PROJECT_NAME}_test_sim_message_md5 test/ros/test_sim_message_md5.cpp)
  target_link_libraries(${PROJECT_NAME}_test_sim_message_md5 ${catkin_LIBRARIES} gtest_main)
  add_dependencies(${PROJECT_NAME}_test_sim_message_md5 ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
endif()

# ---- the node -------------------------------------------------------------------------------------
add_executable(${PROJECT_NAME}_sim_baxter
  src/nodes/sim_baxter.cpp src/nodes/sim_baxter_node.cpp src/nodes/sim_baxter_camera.cpp)
set_target_properties(${PROJECT_NAME}_sim_baxter PROPERTIES OUTPUT_NAME sim_baxter)
target_link_libraries(${PROJECT_NAME}_sim_baxter baxter_pivoting_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_sim_baxter ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
install(TARGETS ${PROJECT_NAME}_sim_baxter RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# tf2_ros's static_transform_publisher is not packaged on Debian 12: launch/pivot_frames.launch uses this.
add_executable(${PROJECT_NAME}_static_frame_publisher src/nodes/static_frame_publisher.cpp)
set_target_properties(${PROJECT_NAME}_static_frame_publisher PROPERTIES OUTPUT_NAME static_frame_publisher)
target_link_libraries(${PROJECT_NAME}_static_frame_publisher ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_static_frame_publisher ${catkin_EXPORTED_TARGETS})
install(TARGETS ${PROJECT_NAME}_static_frame_publisher RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---- rostests: the node against test nodes (gtest executables in test/ros/) ----------------------
if(CATKIN_ENABLE_TESTING)
  function(sim_baxter_rostest name launch_file)
    add_executable(${PROJECT_NAME}_test_${name} EXCLUDE_FROM_ALL ${ARGN})
    target_link_libraries(${PROJECT_NAME}_test_${name} baxter_pivoting_core ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
    add_dependencies(${PROJECT_NAME}_test_${name} ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
    add_dependencies(tests ${PROJECT_NAME}_test_${name})
    add_rostest(${launch_file} DEPENDENCIES ${PROJECT_NAME}_test_${name} ${PROJECT_NAME}_sim_baxter
                ${PROJECT_NAME}_static_frame_publisher)
  endfunction()
  sim_baxter_rostest(sim_arm test/ros/sim_arm.test test/ros/test_sim_baxter_arm.cpp)
  sim_baxter_rostest(sim_gripper test/ros/sim_gripper.test test/ros/test_sim_baxter_gripper.cpp)
  sim_baxter_rostest(sim_tool test/ros/sim_tool_abrupt.test test/ros/test_sim_baxter_tool.cpp)
  add_rostest(test/ros/sim_tool_gentle.test DEPENDENCIES ${PROJECT_NAME}_test_sim_tool ${PROJECT_NAME}_sim_baxter
              ${PROJECT_NAME}_static_frame_publisher)
  sim_baxter_rostest(sim_camera test/ros/sim_camera.test test/ros/test_sim_baxter_camera.cpp)
  add_rostest(test/ros/sim_camera_hz.test DEPENDENCIES ${PROJECT_NAME}_sim_baxter ${PROJECT_NAME}_static_frame_publisher)
  add_rostest(test/ros/sim_bad_parameter.test DEPENDENCIES ${PROJECT_NAME}_sim_baxter ${PROJECT_NAME}_static_frame_publisher)
endif()

# ---- bench: cost of the physics step and of a camera frame ---------------------------------------
pivot_add_bench(sim_baxter bench/bench_sim_baxter.cpp)
