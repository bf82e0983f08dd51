# The friction estimator (issue 4): the friction_estimator node, its rostest and its bench.
add_executable(${PROJECT_NAME}_friction_estimator src/nodes/friction_estimator_node.cpp)
set_target_properties(${PROJECT_NAME}_friction_estimator PROPERTIES OUTPUT_NAME friction_estimator)
target_link_libraries(${PROJECT_NAME}_friction_estimator baxter_pivoting_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_friction_estimator ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
install(TARGETS ${PROJECT_NAME}_friction_estimator RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

pivot_add_bench(estimator bench/bench_estimator.cpp)

if(CATKIN_ENABLE_TESTING)
  add_rostest(test/ros/friction_estimator.test DEPENDENCIES ${PROJECT_NAME}_friction_estimator)
endif()
