# Friction estimator: node `friction_estimator`, its rostest and its bench.
pivot_add_node(friction_estimator src/nodes/friction_estimator/friction_estimator_node.cpp
               src/nodes/friction_estimator/friction_estimator_ros.cpp
               src/nodes/friction_estimator/friction_estimator_settings.cpp)
pivot_add_bench(estimator bench/bench_estimator.cpp)
pivot_add_bench(grasp bench/bench_grasp.cpp)

if(CATKIN_ENABLE_TESTING)
  add_rostest(test/ros/friction_estimator.test DEPENDENCIES ${PROJECT_NAME}_friction_estimator)
  # config/estimator.yaml against the loader: every key read, every key read there.
  pivot_add_params_test(estimator src/nodes/friction_estimator/friction_estimator_settings.cpp)
  # Killed mid-goal on pivot_demo.launch: the goal aborts naming it, it respawns with its observations.
  pivot_add_e2e_rostest(e2e_fault_estimator)
endif()
