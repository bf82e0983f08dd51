# The package's build helpers, used by every cmake/areas/*.cmake file.

# pivot_add_node(<name> <sources...>): the node executable baxter_pivoting_<name>, installed, with
# `rosrun baxter_pivoting <name>` as its name; it links the core and waits for the generated messages.
function(pivot_add_node name)
  add_executable(${PROJECT_NAME}_${name} ${ARGN})
  set_target_properties(${PROJECT_NAME}_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(${PROJECT_NAME}_${name} baxter_pivoting_core ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_${name} ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
  install(TARGETS ${PROJECT_NAME}_${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endfunction()

# pivot_add_bench(<name> <sources...>): a benchmark program bench_<name>, run by `make bench`
# (scripts/run_bench), never by the tests; it prints Markdown lines for bench/RESULTS.md.
add_custom_target(${PROJECT_NAME}_benches)
function(pivot_add_bench name)
  add_executable(${PROJECT_NAME}_bench_${name} ${ARGN})
  set_target_properties(${PROJECT_NAME}_bench_${name} PROPERTIES OUTPUT_NAME bench_${name})
  target_link_libraries(${PROJECT_NAME}_bench_${name} baxter_pivoting_core ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_bench_${name} ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
  add_dependencies(${PROJECT_NAME}_benches ${PROJECT_NAME}_bench_${name})
endfunction()

# pivot_add_test_node(<name> <sources...>): an executable that only rostests launch (a gtest inside
# a node, or a scripted stand-in); built by `catkin_make tests`, not installed.
function(pivot_add_test_node name)
  add_executable(${PROJECT_NAME}_${name} EXCLUDE_FROM_ALL ${ARGN})
  set_target_properties(${PROJECT_NAME}_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(${PROJECT_NAME}_${name} baxter_pivoting_core ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_${name} ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests ${PROJECT_NAME}_${name})
endfunction()

# pivot_add_params_test(<node> <loader sources...>): config/<yaml> against the node's loader (every
# key read, every key read there, every config/schema.yaml range enforced): the test node test_<node>_node_params built from
# test/ros/test_<node>_node_params.cpp and the loader's sources, and test/ros/<node>_node_params.test.
function(pivot_add_params_test node)
  pivot_add_test_node(test_${node}_node_params test/ros/test_${node}_node_params.cpp ${ARGN})
  # The schema's table (baxter_pivoting/param_schema.h), generated from config/schema.yaml.
  target_include_directories(${PROJECT_NAME}_test_${node}_node_params PRIVATE ${PIVOT_SCHEMA_INCLUDE_DIR})
  add_dependencies(${PROJECT_NAME}_test_${node}_node_params ${PROJECT_NAME}_param_schema)
  add_rostest(test/ros/${node}_node_params.test DEPENDENCIES ${PROJECT_NAME}_test_${node}_node_params)
endfunction()

# pivot_add_e2e_rostest(<names...>): test/ros/<name>.test on pivot_demo.launch, after every node it
# starts is built.
set(PIVOT_DEMO_NODES)
foreach(node executor planner friction_estimator tag_angle sim_baxter static_frame_publisher)
  list(APPEND PIVOT_DEMO_NODES ${PROJECT_NAME}_${node})
endforeach()
function(pivot_add_e2e_rostest)
  foreach(name ${ARGN})
    add_rostest(test/ros/${name}.test DEPENDENCIES ${PIVOT_DEMO_NODES})
  endforeach()
endfunction()
