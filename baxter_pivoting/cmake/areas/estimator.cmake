# Friction estimator: node `friction_estimator`, its rostest and its bench.
pivot_add_node(friction_estimator src/nodes/friction_estimator/friction_estimator_node.cpp
               src/nodes/friction_estimator/friction_estimator_ros.cpp)
pivot_add_bench(estimator bench/bench_estimator.cpp)

if(CATKIN_ENABLE_TESTING)
  add_rostest(test/ros/friction_estimator.test DEPENDENCIES ${PROJECT_NAME}_friction_estimator)
endif()
