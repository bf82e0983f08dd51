# Friction estimator: node `friction_estimator`, its rostest and its bench.
pivot_add_node(friction_estimator src/nodes/friction_estimator/friction_estimator_node.cpp
               src/nodes/friction_estimator/friction_estimator_ros.cpp
               src/nodes/friction_estimator/friction_estimator_settings.cpp)
pivot_add_bench(estimator bench/bench_estimator.cpp)

if(CATKIN_ENABLE_TESTING)
  add_rostest(test/ros/friction_estimator.test DEPENDENCIES ${PROJECT_NAME}_friction_estimator)
  # config/estimator.yaml against the loader: every key read, every key read there.
  pivot_add_test_node(test_estimator_node_params
    test/ros/test_estimator_node_params.cpp
    src/nodes/friction_estimator/friction_estimator_settings.cpp)
  add_rostest(test/ros/estimator_node_params.test DEPENDENCIES ${PROJECT_NAME}_test_estimator_node_params)
  # Killed mid-goal on pivot_demo.launch: the goal aborts naming it, it respawns with its observations.
  set(PIVOT_FAULT_NODES)
  foreach(node executor planner friction_estimator tag_angle sim_baxter static_frame_publisher)
    list(APPEND PIVOT_FAULT_NODES ${PROJECT_NAME}_${node})
  endforeach()
  add_rostest(test/ros/e2e_fault_estimator.test DEPENDENCIES ${PIVOT_FAULT_NODES})
endif()
