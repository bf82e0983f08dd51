// Every core header together with every generated message, service, action and dynamic_reconfigure
// header in one translation unit. The core and the generated code share the namespace baxter_pivoting, so a core
// type named like a generated one (PivotGoal, PivotAction, PivotResult<T> all did once) stops this
// file from compiling, and CI fails. When adding a header or an interface file, add it here.
#include <gtest/gtest.h>

#include <type_traits>

// The ROS-free core.
#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/dynamics/release_model.h"
#include "baxter_pivoting/estimator/friction_config.h"
#include "baxter_pivoting/estimator/friction_estimator.h"
#include "baxter_pivoting/estimator/friction_fit.h"
#include "baxter_pivoting/estimator/friction_observation.h"
#include "baxter_pivoting/estimator/friction_observation_store.h"
#include "baxter_pivoting/execution/algorithm1.h"
#include "baxter_pivoting/execution/attempt_log.h"
#include "baxter_pivoting/execution/grip_torque.h"
#include "baxter_pivoting/execution/gripper_mapping.h"
#include "baxter_pivoting/execution/gripper_timing.h"
#include "baxter_pivoting/execution/joint_move.h"
#include "baxter_pivoting/execution/pivot_goal.h"
#include "baxter_pivoting/execution/pivot_session.h"
#include "baxter_pivoting/execution/plane_gravity.h"
#include "baxter_pivoting/execution/reach_fallback.h"
#include "baxter_pivoting/execution/reach_motion.h"
#include "baxter_pivoting/execution/stage1_profile.h"
#include "baxter_pivoting/execution/stage1_timing.h"
#include "baxter_pivoting/execution/target_pose.h"
#include "baxter_pivoting/kinematics/arm_dynamics.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/envelope_computation.h"
#include "baxter_pivoting/kinematics/finger_geometry.h"
#include "baxter_pivoting/kinematics/joint_acceleration_limits.h"
#include "baxter_pivoting/kinematics/pose_ik.h"
#include "baxter_pivoting/kinematics/position_ik.h"
#include "baxter_pivoting/kinematics/stage1_check.h"
#include "baxter_pivoting/kinematics/stage1_law.h"
#include "baxter_pivoting/execution/arm_motions.h"
#include "baxter_pivoting/execution/arm_port.h"
#include "baxter_pivoting/execution/pivot_stages.h"
#include "baxter_pivoting/execution/session_types.h"
#include "baxter_pivoting/kinematics/urdf_joints.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"
#include "baxter_pivoting/planner/pivot_mdp.h"
#include "baxter_pivoting/planner/pivot_planner.h"
#include "baxter_pivoting/sim/flat_json.h"
#include "baxter_pivoting/sim/sim_arm.h"
#include "baxter_pivoting/sim/sim_gripper.h"
#include "baxter_pivoting/sim/sim_head.h"
#include "baxter_pivoting/sim/sim_io.h"
#include "baxter_pivoting/sim/sim_tool.h"
#include "baxter_pivoting/sim/sim_world.h"
#include "baxter_pivoting/tag/tag_detector.h"
#include "baxter_pivoting/tag/tag_family.h"
#include "baxter_pivoting/tag/tag_geometry.h"
#include "baxter_pivoting/tag/tag_renderer.h"
#include "baxter_pivoting/testing/paper_action_grid.h"
#include "baxter_pivoting/testing/baxter_arm.h"
#include "baxter_pivoting/testing/tag_scene.h"
#include "baxter_pivoting/testing/planner_monte_carlo.h"
#include "baxter_pivoting/testing/session_sim_world.h"
#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/copy_fields.h"
#include "baxter_pivoting/util/validation.h"
#include "baxter_pivoting/viz/pivot_scene.h"

// The node-side helpers.
#include "baxter_pivoting/ros/baxter_msgs.h"
#include "baxter_pivoting/ros/params.h"
#include "baxter_pivoting/ros/envelope_params.h"
#include "baxter_pivoting/ros/release_params.h"
#include "baxter_pivoting/ros/reconfigure_keys.h"

// Generated from msg/, srv/ and action/.
#include "baxter_pivoting/AttemptRecord.h"
#include "baxter_pivoting/FrictionEstimate.h"
#include "baxter_pivoting/PivotObservation.h"
#include "baxter_pivoting/PlanAnswered.h"
#include "baxter_pivoting/ToolAngle.h"
#include "baxter_pivoting/AddObservation.h"
#include "baxter_pivoting/MeasureAngle.h"
#include "baxter_pivoting/PlanPivot.h"
#include "baxter_pivoting/ReplayObservations.h"
#include "baxter_pivoting/ResetFriction.h"
#include "baxter_pivoting/SetSimInput.h"
#include "baxter_pivoting/SetToolAngle.h"
#include "baxter_pivoting/PivotAction.h"

// Generated from cfg/ (dynamic_reconfigure).
#include "baxter_pivoting/ExecutorConfig.h"
#include "baxter_pivoting/ExecutorGraspConfig.h"
#include "baxter_pivoting/TagAngleDetectorConfig.h"
#include "baxter_pivoting/TagAngleStillnessConfig.h"

// Baxter's messages.
#include "baxter_core_msgs/AssemblyState.h"
#include "baxter_core_msgs/DigitalIOState.h"
#include "baxter_core_msgs/EndEffectorCommand.h"
#include "baxter_core_msgs/EndEffectorProperties.h"
#include "baxter_core_msgs/EndEffectorState.h"
#include "baxter_core_msgs/EndpointState.h"
#include "baxter_core_msgs/HeadPanCommand.h"
#include "baxter_core_msgs/HeadState.h"
#include "baxter_core_msgs/JointCommand.h"
#include "baxter_core_msgs/NavigatorState.h"
#include "baxter_core_msgs/SolvePositionIK.h"

namespace baxter_pivoting {
namespace {
// The names both sides use for the same idea stay distinct types.
TEST(HeaderNames, CoreAndGeneratedTypesAreDistinct) {
  EXPECT_FALSE((std::is_same<GoalRegion, PivotGoal>::value));
  EXPECT_FALSE((std::is_same<PivotCommand, PivotAction>::value));
  EXPECT_FALSE((std::is_same<FrictionObservation, PivotObservation>::value));
  EXPECT_FALSE((std::is_same<JointCommand, PivotCommand>::value));
}
}  // namespace
}  // namespace baxter_pivoting
