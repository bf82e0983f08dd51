# Benchmarks: plain executables run by `make bench` (scripts/run_bench), never by the tests.
# Each prints Markdown lines that scripts/run_bench collects into bench/RESULTS.md.
add_custom_target(${PROJECT_NAME}_benches)
function(pivot_add_bench name)
  add_executable(${PROJECT_NAME}_bench_${name} ${ARGN})
  set_target_properties(${PROJECT_NAME}_bench_${name} PROPERTIES OUTPUT_NAME bench_${name})
  target_link_libraries(${PROJECT_NAME}_bench_${name} baxter_pivoting_core ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_bench_${name} ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
  add_dependencies(${PROJECT_NAME}_benches ${PROJECT_NAME}_bench_${name})
endfunction()
