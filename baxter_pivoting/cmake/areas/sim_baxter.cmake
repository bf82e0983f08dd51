# Simulated Baxter: node `sim_baxter`, the frame publisher the launch files use, rostests, bench.

# MuJoCo (world/physics: mujoco): the PyPI wheel's libmujoco and C headers, pinned; scripts/install_deps
# (scripts/install_mujoco) puts the wheel in a venv at /opt/baxter_pivoting/mujoco-<version>
# (docs/sim_baxter.md). Another copy: -Dbaxter_pivoting_MUJOCO_ROOT=<the wheel's mujoco/ folder>.
set(${PROJECT_NAME}_MUJOCO_VERSION 4.0.0)
set(${PROJECT_NAME}_MUJOCO_ROOT "" CACHE PATH "folder with libmujoco.so.<version> and include/mujoco/mujoco.h")
if(NOT ${PROJECT_NAME}_MUJOCO_ROOT)
  file(GLOB ${PROJECT_NAME}_MUJOCO_ROOTS
    "/opt/${PROJECT_NAME}/mujoco-${${PROJECT_NAME}_MUJOCO_VERSION}/lib/python3*/site-packages/mujoco")
  if(${PROJECT_NAME}_MUJOCO_ROOTS)
    list(GET ${PROJECT_NAME}_MUJOCO_ROOTS 0 ${PROJECT_NAME}_MUJOCO_FOUND)
    set(${PROJECT_NAME}_MUJOCO_ROOT "${${PROJECT_NAME}_MUJOCO_FOUND}" CACHE PATH "" FORCE)
  endif()
endif()
set(PIVOT_MUJOCO_ROOT "${${PROJECT_NAME}_MUJOCO_ROOT}")
set(PIVOT_MUJOCO_VERSION "${${PROJECT_NAME}_MUJOCO_VERSION}")
if(NOT EXISTS "${PIVOT_MUJOCO_ROOT}/libmujoco.so.${PIVOT_MUJOCO_VERSION}" OR
   NOT EXISTS "${PIVOT_MUJOCO_ROOT}/include/mujoco/mujoco.h")
  message(FATAL_ERROR "MuJoCo ${PIVOT_MUJOCO_VERSION} not found (${PROJECT_NAME}_MUJOCO_ROOT='${PIVOT_MUJOCO_ROOT}'): run scripts/install_deps")
endif()
add_library(pivot_mujoco SHARED IMPORTED)
set_target_properties(pivot_mujoco PROPERTIES
  IMPORTED_LOCATION "${PIVOT_MUJOCO_ROOT}/libmujoco.so.${PIVOT_MUJOCO_VERSION}"
  IMPORTED_SONAME "libmujoco.so.${PIVOT_MUJOCO_VERSION}"
  INTERFACE_INCLUDE_DIRECTORIES "${PIVOT_MUJOCO_ROOT}/include")
# The MuJoCo world, apart from the ROS-free core so that only what runs it needs libmujoco.
add_library(${PROJECT_NAME}_mujoco_world src/core/sim/mujoco_world.cpp src/core/sim/mujoco_world_tool.cpp)
target_link_libraries(${PROJECT_NAME}_mujoco_world PUBLIC ${PROJECT_NAME}_core PRIVATE pivot_mujoco)
# libmujoco stays in its venv: the install space finds it through the RPATH.
set_target_properties(${PROJECT_NAME}_mujoco_world PROPERTIES INSTALL_RPATH "${PIVOT_MUJOCO_ROOT}")
install(TARGETS ${PROJECT_NAME}_mujoco_world
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

pivot_add_node(sim_baxter
  src/nodes/sim_baxter/sim_baxter_node.cpp
  src/nodes/sim_baxter/sim_baxter_ros.cpp
  src/nodes/sim_baxter/sim_baxter_camera.cpp
  src/nodes/sim_baxter/sim_baxter_ik.cpp
  src/nodes/sim_baxter/sim_baxter_peripherals.cpp
  src/nodes/sim_baxter/sim_baxter_settings.cpp)
target_link_libraries(${PROJECT_NAME}_sim_baxter ${PROJECT_NAME}_mujoco_world)
# tf2_ros's static_transform_publisher is not packaged on Debian 12: launch/pivot_frames.launch uses this.
pivot_add_node(static_frame_publisher src/nodes/static_frame_publisher/static_frame_publisher_node.cpp)
# The pivot frame from config/gripper.yaml's finger geometry (launch/pivot_frames.launch).
pivot_add_node(pivot_frame_publisher src/nodes/static_frame_publisher/pivot_frame_publisher_node.cpp)
pivot_add_bench(sim_baxter bench/bench_sim_baxter.cpp)
pivot_add_bench(mujoco_world bench/bench_mujoco_world.cpp)
target_link_libraries(${PROJECT_NAME}_bench_mujoco_world ${PROJECT_NAME}_mujoco_world)

if(CATKIN_ENABLE_TESTING)
  # The MuJoCo world itself: pivoting emerges from the pads' friction (a core-style gtest).
  catkin_add_gtest(${PROJECT_NAME}_core_test_mujoco_world test/core/sim/test_mujoco_world.cpp)
  target_link_libraries(${PROJECT_NAME}_core_test_mujoco_world ${PROJECT_NAME}_mujoco_world gtest_main)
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
  # /pivot/sim/regrasp (r and the tag as tag_angle sees it) and the gripper's force at d0.
  pivot_add_test_node(test_sim_grasp test/ros/test_sim_baxter_grasp.cpp)
  add_rostest(test/ros/sim_grasp.test DEPENDENCIES ${PROJECT_NAME}_test_sim_grasp ${PIVOT_SIM_NODES}
              ${PROJECT_NAME}_tag_angle)
  add_rostest(test/ros/sim_grasp_mujoco.test DEPENDENCIES ${PROJECT_NAME}_test_sim_grasp ${PIVOT_SIM_NODES}
              ${PROJECT_NAME}_tag_angle)
  # config/sim.yaml against the loader: every key read, every key read there.
  pivot_add_params_test(sim_baxter src/nodes/sim_baxter/sim_baxter_settings.cpp)
  target_link_libraries(${PROJECT_NAME}_test_sim_baxter_node_params ${PROJECT_NAME}_mujoco_world)
  # Clients that behave like Rethink's SDK 1.2 (test/ros/sdk_client.py, test_sdk_*.py).
  add_rostest(test/ros/sdk_gripper.test DEPENDENCIES ${PIVOT_SIM_NODES})
  add_rostest(test/ros/sdk_trajectory.test DEPENDENCIES ${PIVOT_SIM_NODES})
  # The same trajectory follower on the MuJoCo world (world/physics: mujoco).
  add_rostest(test/ros/sdk_trajectory_mujoco.test DEPENDENCIES ${PIVOT_SIM_NODES})
  # 0.79 rad end to end on the MuJoCo world, from its calibrated friction.
  pivot_add_e2e_rostest(e2e_mujoco_calibrated)
  # Fig. 9 on the MuJoCo world: from the paper's guess (mu 0.1, xi 1) to 0.79 rad within 8 attempts.
  pivot_add_e2e_rostest(e2e_mujoco_fig9)
  # The head, IO and navigators as baxter_interface's Head, DigitalIO, AnalogIO and Navigator use them.
  add_rostest(test/ros/sim_peripherals.test DEPENDENCIES ${PIVOT_SIM_NODES})
  # Baxter's IK service as Rethink's ik_service_client.py calls it.
  add_rostest(test/ros/sim_ik_service.test DEPENDENCIES ${PIVOT_SIM_NODES})
  # Either URDF (with our extended fingers, or fingerless like Rethink's baxter.urdf).
  add_rostest(test/ros/sim_urdf_fingers.test DEPENDENCIES ${PIVOT_SIM_NODES})
  add_rostest(test/ros/sim_urdf_no_fingers.test DEPENDENCIES ${PIVOT_SIM_NODES})
endif()
