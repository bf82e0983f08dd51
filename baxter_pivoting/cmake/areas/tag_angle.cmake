# Tag angle: node `tag_angle`, its rostests (with a rendering test camera, and on the simulator's
# camera) and its bench.
pivot_add_node(tag_angle src/nodes/tag_angle/tag_angle_node.cpp src/nodes/tag_angle/tag_angle_ros.cpp
               src/nodes/tag_angle/tag_angle_reconfigure.cpp)
pivot_add_bench(tag_angle bench/bench_tag_angle.cpp)

if(CATKIN_ENABLE_TESTING)
  # The rostests' camera: renders the tag with the core TagRenderer, like the simulator's camera.
  pivot_add_test_node(tag_test_camera test/ros/tag_test_camera.cpp)
  add_rostest(test/ros/tag_angle.test DEPENDENCIES ${PROJECT_NAME}_tag_angle ${PROJECT_NAME}_tag_test_camera)
  # Its dynamic_reconfigure servers: reported, clamped, applied from the next measure_angle request.
  add_rostest(test/ros/tag_angle_reconfigure.test DEPENDENCIES ${PROJECT_NAME}_tag_angle
              ${PROJECT_NAME}_tag_test_camera)
  add_rostest(test/ros/tag_angle_failures.test DEPENDENCIES ${PROJECT_NAME}_tag_angle ${PROJECT_NAME}_tag_test_camera
              ${PROJECT_NAME}_static_frame_publisher)
  # config/camera.yaml against the loader: every key read, every key read there.
  pivot_add_params_test(tag_angle)
  set(PIVOT_TAG_SIM_TARGETS ${PROJECT_NAME}_tag_angle ${PROJECT_NAME}_sim_baxter ${PROJECT_NAME}_static_frame_publisher)
  add_rostest(test/ros/tag_angle_sim.test DEPENDENCIES ${PIVOT_TAG_SIM_TARGETS})
  add_rostest(test/ros/tag_angle_sim_out_of_view.test DEPENDENCIES ${PIVOT_TAG_SIM_TARGETS})
endif()
