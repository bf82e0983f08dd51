# Planner: node `planner` (service /pivot/plan), its rostests and benches.
pivot_add_node(planner src/nodes/planner/planner_node.cpp src/nodes/planner/planner_ros.cpp
  src/nodes/planner/planner_settings.cpp)
pivot_add_bench(planner bench/bench_planner.cpp)
pivot_add_bench(planner_noise bench/bench_planner_noise.cpp)

# The round-trip client the service bench (bench/bench_planner_service.py) runs against a live
# node; not named bench_* because it needs a master and the planner running.
add_executable(${PROJECT_NAME}_planner_roundtrip_client bench/planner_roundtrip_client.cpp)
set_target_properties(${PROJECT_NAME}_planner_roundtrip_client PROPERTIES OUTPUT_NAME planner_roundtrip_client)
target_link_libraries(${PROJECT_NAME}_planner_roundtrip_client ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_planner_roundtrip_client ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
add_dependencies(${PROJECT_NAME}_benches ${PROJECT_NAME}_planner ${PROJECT_NAME}_planner_roundtrip_client)

# The launch-prefix of the single-node launch files (planner, friction_estimator, tag_angle): fills
# in the shared parameters only where absent. They name it by $(find baxter_pivoting)/scripts/.
# In share/, where the launch files find it, not bin/ (it is no user command).
#catkin_lint: ignore_once wrong_bin_install_destination
install(PROGRAMS scripts/load_absent_params DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)

if(CATKIN_ENABLE_TESTING)
  add_rostest(test/ros/planner.test DEPENDENCIES ${PROJECT_NAME}_planner)
  add_rostest(test/ros/planner_v21.test DEPENDENCIES ${PROJECT_NAME}_planner)
  # config/planner.yaml against the loader: every key read, every key read there.
  pivot_add_params_test(planner src/nodes/planner/planner_settings.cpp)
  # Killed mid-goal on pivot_demo.launch: the goal aborts naming it, it respawns, the next goal works.
  pivot_add_e2e_rostest(e2e_fault_planner)
  # scripts/pivot_client notices an action server killed mid-goal and exits 3.
  add_rostest(test/ros/e2e_fault_client.test)
  # The single-node launch files against a running stack's shared parameters.
  add_rostest(test/ros/planner_shared_params.test
              DEPENDENCIES ${PROJECT_NAME}_planner ${PROJECT_NAME}_friction_estimator ${PROJECT_NAME}_tag_angle)
endif()
