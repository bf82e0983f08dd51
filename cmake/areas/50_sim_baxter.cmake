# Simulated Baxter (issue 5): the sim_baxter node, its rostests and benches.
#
# The shared arm kinematics (src/core/arm_kinematics.cpp) parses URDF text with urdfdom, which the
# top-level CMakeLists does not link into the core: add it here, PUBLIC, so the core's gtests and
# every node that links the core get it.
find_package(urdfdom REQUIRED)
target_include_directories(baxter_pivoting_core PUBLIC ${urdfdom_INCLUDE_DIRS})
target_link_libraries(baxter_pivoting_core PUBLIC ${urdfdom_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  # md5sums of the Baxter-compatible messages (needs the generated headers, so not a core test).
  catkin_add_gtest(${PROJECT_NAME}_test_sim_message_md5 test/ros/test_sim_message_md5.cpp)
  target_link_libraries(${PROJECT_NAME}_test_sim_message_md5 ${catkin_LIBRARIES} gtest_main)
  add_dependencies(${PROJECT_NAME}_test_sim_message_md5 ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
endif()
