# Simulated Baxter: node `sim_baxter`, the frame publisher the launch files use, rostests, bench.
pivot_add_node(sim_baxter
  src/nodes/sim_baxter/sim_baxter_node.cpp
  src/nodes/sim_baxter/sim_baxter_ros.cpp
  src/nodes/sim_baxter/sim_baxter_camera.cpp
  src/nodes/sim_baxter/sim_baxter_ik.cpp
  src/nodes/sim_baxter/sim_baxter_peripherals.cpp
  src/nodes/sim_baxter/sim_baxter_settings.cpp)
# tf2_ros's static_transform_publisher is not packaged on Debian 12: launch/pivot_frames.launch uses this.
pivot_add_node(static_frame_publisher src/nodes/static_frame_publisher/static_frame_publisher_node.cpp)
# The pivot frame from config/gripper.yaml's finger geometry (launch/pivot_frames.launch).
pivot_add_node(pivot_frame_publisher src/nodes/static_frame_publisher/pivot_frame_publisher_node.cpp)
pivot_add_bench(sim_baxter bench/bench_sim_baxter.cpp)

if(CATKIN_ENABLE_TESTING)
  # md5sums of the Baxter messages (needs the generated headers, so not a core test).
  catkin_add_gtest(${PROJECT_NAME}_test_sim_message_md5 test/ros/test_sim_message_md5.cpp)
  target_link_libraries(${PROJECT_NAME}_test_sim_message_md5 ${catkin_LIBRARIES} gtest_main)
  add_dependencies(${PROJECT_NAME}_test_sim_message_md5 ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})

  set(PIVOT_SIM_NODES ${PROJECT_NAME}_sim_baxter ${PROJECT_NAME}_static_frame_publisher
      ${PROJECT_NAME}_pivot_frame_publisher)
  # The node against gtest test nodes (test/ros/test_sim_baxter_*.cpp).
  function(sim_baxter_rostest name launch_file)
    pivot_add_test_node(test_${name} ${ARGN})
    add_rostest(${launch_file} DEPENDENCIES ${PROJECT_NAME}_test_${name} ${PIVOT_SIM_NODES})
  endfunction()
  sim_baxter_rostest(sim_arm test/ros/sim_arm.test test/ros/test_sim_baxter_arm.cpp)
  sim_baxter_rostest(sim_gripper test/ros/sim_gripper.test test/ros/test_sim_baxter_gripper.cpp)
  # TORQUE_MODE streamed like joint_torque_springs.py (C++: the expectation needs ArmDynamics).
  sim_baxter_rostest(sim_torque test/ros/sim_torque.test test/ros/test_sim_baxter_torque.cpp)
  sim_baxter_rostest(sim_tool test/ros/sim_tool_abrupt.test test/ros/test_sim_baxter_tool.cpp)
  add_rostest(test/ros/sim_tool_gentle.test DEPENDENCIES ${PROJECT_NAME}_test_sim_tool ${PIVOT_SIM_NODES})
  # The world differs from the belief (world_r, world_finger_offset): the tool follows the world.
  add_rostest(test/ros/sim_tool_world.test DEPENDENCIES ${PROJECT_NAME}_test_sim_tool ${PIVOT_SIM_NODES})
  sim_baxter_rostest(sim_camera test/ros/sim_camera.test test/ros/test_sim_baxter_camera.cpp)
  add_rostest(test/ros/sim_camera_hz.test DEPENDENCIES ${PIVOT_SIM_NODES})
  add_rostest(test/ros/sim_bad_parameter.test DEPENDENCIES ${PIVOT_SIM_NODES})
  # config/sim.yaml against the loader: every key read, every key read there.
  pivot_add_params_test(sim_baxter src/nodes/sim_baxter/sim_baxter_settings.cpp)
  # Clients that behave like Rethink's SDK 1.2 (test/ros/sdk_client.py, test_sdk_*.py).
  add_rostest(test/ros/sdk_gripper.test DEPENDENCIES ${PIVOT_SIM_NODES})
  add_rostest(test/ros/sdk_trajectory.test DEPENDENCIES ${PIVOT_SIM_NODES})
  # The head, IO and navigators as baxter_interface's Head, DigitalIO, AnalogIO and Navigator use them.
  add_rostest(test/ros/sim_peripherals.test DEPENDENCIES ${PIVOT_SIM_NODES})
  # Baxter's IK service as Rethink's ik_service_client.py calls it.
  add_rostest(test/ros/sim_ik_service.test DEPENDENCIES ${PIVOT_SIM_NODES})
  # Either URDF (with our extended fingers, or fingerless like Rethink's baxter.urdf).
  add_rostest(test/ros/sim_urdf_fingers.test DEPENDENCIES ${PIVOT_SIM_NODES})
  add_rostest(test/ros/sim_urdf_no_fingers.test DEPENDENCIES ${PIVOT_SIM_NODES})
endif()
