# Planner: node `planner` (service /pivot/plan), its rostests and benches.
pivot_add_node(planner src/nodes/planner/planner_node.cpp src/nodes/planner/planner_ros.cpp)
pivot_add_bench(planner bench/bench_planner.cpp)

# The round-trip client the service bench (bench/bench_planner_service.py) runs against a live
# node; not named bench_* because it needs a master and the planner running.
add_executable(${PROJECT_NAME}_planner_roundtrip_client bench/planner_roundtrip_client.cpp)
set_target_properties(${PROJECT_NAME}_planner_roundtrip_client PROPERTIES OUTPUT_NAME planner_roundtrip_client)
target_link_libraries(${PROJECT_NAME}_planner_roundtrip_client ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_planner_roundtrip_client ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
add_dependencies(${PROJECT_NAME}_benches ${PROJECT_NAME}_planner ${PROJECT_NAME}_planner_roundtrip_client)

if(CATKIN_ENABLE_TESTING)
  add_rostest(test/ros/planner.test DEPENDENCIES ${PROJECT_NAME}_planner)
  add_rostest(test/ros/planner_v21.test DEPENDENCIES ${PROJECT_NAME}_planner)
endif()
