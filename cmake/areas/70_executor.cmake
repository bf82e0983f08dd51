# Executor area: the /pivot/pivot action server, its client and plotting scripts, the executor's own
# rostest, the end-to-end rostests on the simulated Baxter and the end-to-end bench.
add_executable(${PROJECT_NAME}_executor
  src/nodes/executor_node.cpp
  src/nodes/executor/baxter_arm.cpp
  src/nodes/executor/executor_settings.cpp
  src/nodes/executor/pivot_executor.cpp)
set_target_properties(${PROJECT_NAME}_executor PROPERTIES OUTPUT_NAME executor)
target_link_libraries(${PROJECT_NAME}_executor baxter_pivoting_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_executor ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})

catkin_install_python(PROGRAMS scripts/pivot_client scripts/plot_attempts
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}_executor RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The executor alone against a scripted robot: rejections, aborts, bad parameters.
  add_rostest(test/ros/executor_node.test DEPENDENCIES ${PROJECT_NAME}_executor)
  # End to end: every node of the package on the simulated Baxter.
  set(PIVOT_E2E_NODES ${PROJECT_NAME}_executor)
  foreach(node planner friction_estimator tag_angle sim_baxter static_frame_publisher)
    if(TARGET ${PROJECT_NAME}_${node})
      list(APPEND PIVOT_E2E_NODES ${PROJECT_NAME}_${node})
    endif()
  endforeach()
  file(GLOB PIVOT_E2E_TESTS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/test/ros/e2e_*.test)
  foreach(e2e_test ${PIVOT_E2E_TESTS})
    add_rostest(${e2e_test} DEPENDENCIES ${PIVOT_E2E_NODES})
  endforeach()
endif()
