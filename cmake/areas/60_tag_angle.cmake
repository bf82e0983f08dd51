# Tag angle area: the tag_angle node, its rostests (with a rendering test camera) and its bench.
add_executable(${PROJECT_NAME}_tag_angle src/nodes/tag_angle_node.cpp)
set_target_properties(${PROJECT_NAME}_tag_angle PROPERTIES OUTPUT_NAME tag_angle)
target_link_libraries(${PROJECT_NAME}_tag_angle baxter_pivoting_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_tag_angle ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
install(TARGETS ${PROJECT_NAME}_tag_angle RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The rostests' camera: renders the tag with the core TagRenderer, like the simulator's camera.
  add_executable(${PROJECT_NAME}_tag_test_camera test/ros/tag_test_camera.cpp)
  set_target_properties(${PROJECT_NAME}_tag_test_camera PROPERTIES OUTPUT_NAME tag_test_camera)
  target_link_libraries(${PROJECT_NAME}_tag_test_camera baxter_pivoting_core ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_tag_test_camera ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
  add_rostest(test/ros/tag_angle.test DEPENDENCIES ${PROJECT_NAME}_tag_angle ${PROJECT_NAME}_tag_test_camera)
  add_rostest(test/ros/tag_angle_failures.test DEPENDENCIES ${PROJECT_NAME}_tag_angle ${PROJECT_NAME}_tag_test_camera)
  # On the simulated Baxter's camera (cmake/areas/50_sim_baxter.cmake defines its targets).
  set(PIVOT_TAG_SIM_TARGETS ${PROJECT_NAME}_tag_angle ${PROJECT_NAME}_sim_baxter ${PROJECT_NAME}_static_frame_publisher)
  add_rostest(test/ros/tag_angle_sim.test DEPENDENCIES ${PIVOT_TAG_SIM_TARGETS})
  add_rostest(test/ros/tag_angle_sim_out_of_view.test DEPENDENCIES ${PIVOT_TAG_SIM_TARGETS})
endif()

pivot_add_bench(tag_angle bench/bench_tag_angle.cpp)
