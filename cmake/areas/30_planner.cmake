# The planner (issue 3): node `planner` (service /pivot/plan), its rostest and benches.
add_executable(baxter_pivoting_planner src/nodes/planner_node.cpp src/nodes/planner_ros.cpp)
set_target_properties(baxter_pivoting_planner PROPERTIES OUTPUT_NAME planner)
target_link_libraries(baxter_pivoting_planner baxter_pivoting_core ${catkin_LIBRARIES})
add_dependencies(baxter_pivoting_planner ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})

# The round-trip client the service bench (bench/bench_planner_service.py) runs against a live
# node; not named bench_* because it needs a master and the planner running.
add_executable(baxter_pivoting_planner_roundtrip_client bench/planner_roundtrip_client.cpp)
set_target_properties(baxter_pivoting_planner_roundtrip_client PROPERTIES OUTPUT_NAME planner_roundtrip_client)
target_link_libraries(baxter_pivoting_planner_roundtrip_client baxter_pivoting_core ${catkin_LIBRARIES})
add_dependencies(baxter_pivoting_planner_roundtrip_client ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
add_dependencies(${PROJECT_NAME}_benches baxter_pivoting_planner baxter_pivoting_planner_roundtrip_client)

pivot_add_bench(planner bench/bench_planner.cpp)

install(TARGETS baxter_pivoting_planner RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  add_rostest(test/ros/planner.test DEPENDENCIES baxter_pivoting_planner)
  add_rostest(test/ros/planner_v21.test DEPENDENCIES baxter_pivoting_planner)
endif()
