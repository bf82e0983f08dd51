cmake_minimum_required(VERSION 3.10)
project(baxter_pivoting)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  # The planner and the simulator run tight numeric loops; debug builds make benches meaningless.
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

set(PIVOT_CATKIN_COMPONENTS
  actionlib actionlib_msgs baxter_core_msgs cv_bridge dynamic_reconfigure geometry_msgs image_transport message_generation
  roscpp sensor_msgs std_msgs std_srvs tf2 tf2_eigen tf2_geometry_msgs tf2_ros urdf visualization_msgs)
find_package(catkin REQUIRED COMPONENTS ${PIVOT_CATKIN_COMPONENTS})
find_package(Eigen3 REQUIRED)
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
find_package(apriltag REQUIRED)
# The arm kinematics parse whatever URDF text /robot_description holds.
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)  # the planner fills its table on every hardware thread

# ---- Interfaces: every file in msg/, srv/ and action/ is generated. -------------------------------
add_message_files(FILES AttemptRecord.msg FrictionEstimate.msg Grasp.msg PivotObservation.msg PlanAnswered.msg ToolAngle.msg
  VelocityEnvelopeTable.msg)
add_service_files(FILES
  AddObservation.srv GetVelocityEnvelope.srv MeasureAngle.srv PlanPivot.srv Regrasp.srv ReplayObservations.srv ResetFriction.srv
  SetSimInput.srv
  SetToolAngle.srv)
add_action_files(FILES Pivot.action)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs sensor_msgs std_msgs)

# ---- dynamic_reconfigure: one server per namespace with keys tunable while the stack runs. --------
# Each cfg/<name>.cfg takes its parameters from config/schema.yaml (`reconfigure: true`) through
# scripts/param_schema, so the schema is a dependency of what it generates too.
set(PIVOT_RECONFIGURE_CFGS Executor ExecutorGrasp TagAngleDetector TagAngleStillness)
set(PIVOT_CFG_FILES)
foreach(cfg ${PIVOT_RECONFIGURE_CFGS})
  list(APPEND PIVOT_CFG_FILES cfg/${cfg}.cfg)
endforeach()
generate_dynamic_reconfigure_options(${PIVOT_CFG_FILES})
foreach(cfg ${PIVOT_RECONFIGURE_CFGS})
  add_custom_command(OUTPUT ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_INCLUDE_DESTINATION}/${cfg}Config.h APPEND
    DEPENDS ${PROJECT_SOURCE_DIR}/config/schema.yaml ${PROJECT_SOURCE_DIR}/scripts/param_schema)
endforeach()

# catkin_package cannot export imported targets (apriltag::, Ceres::): export plain variables.
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS actionlib actionlib_msgs baxter_core_msgs cv_bridge dynamic_reconfigure geometry_msgs image_transport
                 message_runtime roscpp sensor_msgs std_msgs std_srvs tf2 tf2_ros urdf visualization_msgs
  DEPENDS EIGEN3)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ---- The ROS-free core: dynamics, planner, estimator, kinematics, tag geometry. -------------------
# Listed explicitly, one line per source file, grouped by domain; the core never includes a ROS header.
set(PIVOT_CORE_SOURCES
  src/core/dynamics/pivot_dynamics.cpp
  src/core/dynamics/release_model.cpp
  src/core/estimator/friction_config.cpp
  src/core/estimator/friction_estimator.cpp
  src/core/estimator/friction_fit.cpp
  src/core/estimator/friction_observation.cpp
  src/core/estimator/friction_observation_store.cpp
  src/core/estimator/friction_residuals.cpp
  src/core/execution/algorithm1.cpp
  src/core/execution/arm_motions.cpp
  src/core/execution/attempt_log.cpp
  src/core/execution/grasp_belief.cpp
  src/core/execution/grip_torque.cpp
  src/core/execution/gripper_mapping.cpp
  src/core/execution/gripper_timing.cpp
  src/core/execution/joint_move.cpp
  src/core/execution/pivot_goal.cpp
  src/core/execution/pivot_session.cpp
  src/core/execution/pivot_session_estimating.cpp
  src/core/execution/pivot_stages.cpp
  src/core/execution/plane_gravity.cpp
  src/core/execution/reach_fallback.cpp
  src/core/execution/reach_motion.cpp
  src/core/execution/stage1_profile.cpp
  src/core/execution/stage1_timing.cpp
  src/core/execution/target_pose.cpp
  src/core/kinematics/arm_dynamics.cpp
  src/core/kinematics/arm_kinematics.cpp
  src/core/kinematics/envelope_computation.cpp
  src/core/kinematics/finger_geometry.cpp
  src/core/kinematics/joint_acceleration_limits.cpp
  src/core/kinematics/pose_ik.cpp
  src/core/kinematics/position_ik.cpp
  src/core/kinematics/stage1_check.cpp
  src/core/kinematics/stage1_law.cpp
  src/core/kinematics/urdf_chain.cpp
  src/core/kinematics/urdf_joints.cpp
  src/core/kinematics/velocity_envelope.cpp
  src/core/planner/grasp_planners.cpp
  src/core/planner/pivot_mdp.cpp
  src/core/planner/pivot_planner.cpp
  src/core/planner/pivot_planner_answers.cpp
  src/core/planner/pivot_planner_solvers.cpp
  src/core/sim/flat_json.cpp
  src/core/sim/sim_arm.cpp
  src/core/sim/sim_gripper.cpp
  src/core/sim/sim_head.cpp
  src/core/sim/sim_io.cpp
  src/core/sim/sim_tool.cpp
  src/core/sim/sim_world.cpp
  src/core/tag/grasp_offset.cpp
  src/core/tag/tag_detector.cpp
  src/core/tag/tag_family.cpp
  src/core/tag/tag_geometry.cpp
  src/core/tag/tag_renderer.cpp
  src/core/viz/pivot_scene.cpp)
add_library(${PROJECT_NAME}_core ${PIVOT_CORE_SOURCES})
# Eigen reaches every target through include_directories() above; urdfdom only the core's sources.
target_include_directories(${PROJECT_NAME}_core PUBLIC include PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core PUBLIC
  Ceres::ceres ${OpenCV_LIBS} apriltag::apriltag apriltag::apriltag-utils ${urdfdom_LIBRARIES} Threads::Threads)

# ---- The parameter schema (config/schema.yaml) -----------------------------------------------------
# scripts/param_schema turns it into the C++ table the nodes' parameter tests check the loaders
# against (every key just outside its range refused by name).
set(PIVOT_SCHEMA_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/schema_include)
add_custom_command(OUTPUT ${PIVOT_SCHEMA_INCLUDE_DIR}/${PROJECT_NAME}/param_schema.h
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/param_schema cxx ${PIVOT_SCHEMA_INCLUDE_DIR}/${PROJECT_NAME}/param_schema.h
  DEPENDS ${PROJECT_SOURCE_DIR}/config/schema.yaml ${PROJECT_SOURCE_DIR}/scripts/param_schema
  COMMENT "param_schema.h from config/schema.yaml")
add_custom_target(${PROJECT_NAME}_param_schema DEPENDS ${PIVOT_SCHEMA_INCLUDE_DIR}/${PROJECT_NAME}/param_schema.h)

# ---- Nodes, their launch tests and benches: one CMake file per area in cmake/areas/. -------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
endif()
include(cmake/pivot_functions.cmake)
foreach(area dynamics planner estimator sim_baxter tag_angle executor envelope viz)
  include(cmake/areas/${area}.cmake)
endforeach()

# ---- Core unit tests: one gtest per core source file, test/core/<domain>/test_<file>.cpp. -------
if(CATKIN_ENABLE_TESTING)
  set(PIVOT_CORE_TESTS
    dynamics/test_pivot_dynamics
    dynamics/test_pivot_dynamics_impl
    dynamics/test_release_model
    estimator/test_friction_config
    estimator/test_friction_estimator
    estimator/test_friction_fit
    estimator/test_friction_observation
    estimator/test_friction_observation_store
    estimator/test_friction_residuals
    execution/test_algorithm1
    execution/test_arm_motions
    execution/test_attempt_log
    execution/test_grip_torque
    execution/test_grasp_belief
    execution/test_gripper_mapping
    execution/test_gripper_timing
    execution/test_joint_move
    execution/test_pivot_goal
    execution/test_pivot_session
    execution/test_pivot_session_grasp
    execution/test_pivot_session_sim
    execution/test_pivot_stages
    execution/test_plane_gravity
    execution/test_reach_fallback
    execution/test_reach_motion
    execution/test_stage1_profile
    execution/test_stage1_timing
    execution/test_target_pose
    kinematics/test_arm_dynamics
    kinematics/test_arm_kinematics
    kinematics/test_envelope_computation
    kinematics/test_finger_geometry
    kinematics/test_joint_acceleration_limits
    kinematics/test_pose_ik
    kinematics/test_position_ik
    kinematics/test_stage1_check
    kinematics/test_stage1_law
    kinematics/test_urdf_joints
    kinematics/test_velocity_envelope
    planner/test_grasp_planners
    planner/test_pivot_mdp
    planner/test_pivot_planner
    planner/test_pivot_planner_solvers
    sim/test_flat_json
    sim/test_sim_arm
    sim/test_sim_gripper
    sim/test_sim_head
    sim/test_sim_io
    sim/test_sim_tool
    sim/test_sim_world
    tag/test_grasp_offset
    tag/test_tag_detector
    tag/test_tag_geometry
    tag/test_tag_renderer
    viz/test_pivot_scene)
  foreach(test_path ${PIVOT_CORE_TESTS})
    get_filename_component(test_name ${test_path} NAME)
    catkin_add_gtest(${PROJECT_NAME}_core_${test_name} test/core/${test_path}.cpp)
    # Debian's catkin links gtest without its main().
    target_link_libraries(${PROJECT_NAME}_core_${test_name} ${PROJECT_NAME}_core gtest_main)
  endforeach()
endif()

# ---- Package-wide checks ---------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  # Every node and test type the launch and test files name exists (after `catkin_make tests`).
  add_rostest(test/ros/launch_executables.test)
  # config/*.yaml and docs/parameters.md hold what config/schema.yaml says (no ROS master).
  catkin_run_tests_target(schema param_schema param_schema.xml
    COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/param_schema check ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/param_schema.xml")
endif()

# ---- Install ---------------------------------------------------------------------------------------
install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# scripts/pivot_client and plot_attempts: cmake/areas/executor.cmake installs them.
# The benchmarks (make bench runs them from the source tree) also work from an install space:
# in share/, not bin/, so that scripts/run_bench does not meet their devel-space relays twice
# (catkin_lint would have them in bin/: deliberately not).
#catkin_lint: ignore_once wrong_bin_install_destination
catkin_install_python(PROGRAMS bench/bench_e2e.py bench/bench_mismatch_e2e.py bench/bench_session_e2e.py bench/bench_planner_contact_e2e.py bench/bench_planner_service.py
  bench/bench_reach_e2e.py bench/bench_direction_e2e.py bench/bench_tools_e2e.py
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/bench)
# The module the end-to-end benches import from their own folder (not a program).
install(FILES bench/pivot_bench.py bench/reset_at_reach_limits.yaml bench/reset_at_reach_limits_velocity_mode.yaml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/bench)
install(TARGETS ${PROJECT_NAME}_planner_roundtrip_client RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
