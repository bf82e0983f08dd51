// The `pivot` action server: Algorithm 1 of Cruciani & Smith on Baxter's interface.
// One goal at a time (actionlib::ActionServer, so that a second goal is rejected with a reason
// rather than preempting the first); each goal runs on its own thread, which polls cancel and the
// robot's health every command cycle and never blocks without a bound.
#pragma once

#include <actionlib/server/action_server.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <atomic>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "baxter_arm.h"
#include "baxter_pivoting/FrictionEstimate.h"
#include "baxter_pivoting/PivotAction.h"
#include "baxter_pivoting/ToolAngle.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/pose_ik.h"
#include "baxter_pivoting/kinematics/stage1_check.h"
#include "baxter_pivoting/kinematics/stage1_law.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"
#include "baxter_pivoting/execution/algorithm1.h"
#include "baxter_pivoting/execution/arm_motions.h"
#include "baxter_pivoting/execution/arm_port.h"
#include "baxter_pivoting/execution/attempt_log.h"
#include "baxter_pivoting/execution/gripper_timing.h"
#include "baxter_pivoting/execution/joint_move.h"
#include "baxter_pivoting/execution/pivot_goal.h"
#include "baxter_pivoting/execution/pivot_session.h"
#include "baxter_pivoting/execution/pivot_stages.h"
#include "baxter_pivoting/execution/plane_gravity.h"
#include "baxter_pivoting/execution/reach_fallback.h"
#include "baxter_pivoting/execution/reach_motion.h"
#include "baxter_pivoting/execution/stage1_profile.h"
#include "baxter_pivoting/execution/target_pose.h"
#include "executor_reconfigure.h"
#include "executor_settings.h"

namespace baxter_pivoting {

/// The ROS adapter of the core PivotSession (execution/pivot_session.h), which runs Algorithm 1's
/// attempt loop: the action server, the service calls, tf and Baxter's topics behind the session's
/// ports; Baxter's limb and gripper behind the ArmPort on which the core runs stages 1-3
/// (execution/pivot_stages.h) and the joint moves (arm_motions.h).
class PivotExecutor : private PivotSessionPorts, private ArmPort {
 public:
  using Server = actionlib::ActionServer<PivotAction>;
  using GoalHandle = Server::GoalHandle;

  PivotExecutor(ros::NodeHandle& nh, const ExecutorSettings& settings, ArmKinematics kinematics);
  ~PivotExecutor() override;

 private:
  void onGoal(GoalHandle gh);
  /// Keeps the detected tool angles of the last seconds (the tool's angle during the cruise).
  void onToolAngle(const ToolAngle::ConstPtr& msg);
  void onCancel(GoalHandle gh);
  void onFriction(const FrictionEstimate::ConstPtr& msg);
  /// The goal's thread: the session's run, then the result.
  void runGoal(GoalHandle gh, std::string label);
  /// The arm made safe unless the goal succeeded; the records written; the goal's end sent.
  void finishGoal(GoalHandle& gh, const SessionOutcome& outcome, const std::string& label);

  // ---- The session's ports (pivot_session.h) ----
  double now() override;
  void log(LogLevel level, const std::string& line) override;
  void publish(const SessionFeedback& feedback) override;
  /// The robot enabled and reporting, the gripper calibrated and configured, the helpers there.
  void prepare() override;
  Eigen::Isometry3d locateTarget() override;
  AngleMeasurement measure() override;
  InPlaneGravity gravity(const Eigen::Isometry3d* target) override;
  PlanAnswer plan(const PlanRequest& request) override;
  /// Stages 1-3; returns the initial angular velocity delivered (deliveredInitialVelocity) and
  /// the stop (reportedStopDeceleration; the cruise's angle as release_angle).
  ExecutedPivot executePivot(double angle, const PlanAnswer& action, const Eigen::Isometry3d* combined) override;
  /// Reach then pivot and pivot then reach on the model (reach_fallback.h), from where the arm is.
  std::pair<FallbackOption, FallbackOption> planFallbacks(double angle, const PlanAnswer& action,
                                                          const Eigen::Isometry3d& target) override;
  void grip() override;
  void resetToStart() override;
  void moveToJoints(const Eigen::VectorXd& joints, bool regrip) override;
  PoseError poseError(const Eigen::Isometry3d& target) override;
  IkSolution solveIk(const Eigen::Isometry3d& target) override;
  EstimateAnswer addObservation(const FrictionObservation& observation) override;
  /// The gripper's rests since the last call, the position mapped to metres (gripper/*).
  std::vector<ContactSample> takeContactSamples() override;
  /// Stage 1's lever and the envelope for the grasp's r (recomputed when r changed); publishes it.
  VelocityEnvelope useGrasp(const GraspState& grasp) override;
  void publishGrasp(const GraspState& grasp);

  /// Calibrates the gripper unless it reports calibrated, within timeouts/gripper.
  void calibrateGripper();
  /// Waits for /pivot/measure_angle, /pivot/plan and /pivot/add_observation (throws naming one
  /// still missing after its call timeout).
  void waitForHelpers();
  InPlaneGravity gravityInPivotFrame();
  /// In-plane gravity with the pivot frame at `base_T_pivot`.
  InPlaneGravity gravityAt(const Eigen::Isometry3d& base_T_pivot) const;
  /// The goal's target pose in the base frame (throws on an unknown frame).
  Eigen::Isometry3d targetInBase(const geometry_msgs::PoseStamped& pose);
  /// Plans the reach to `target` whose final segment is this pivot's stage 1 (throws
  /// CombineInfeasible naming the limit; nothing has moved yet).
  ReachPlan planCombinedReach(double angle, const PlanAnswer& action, const Eigen::Isometry3d& target);
  /// The reach's approach up to where its final segment starts (blend_time before its end), in
  /// velocity mode: the trajectory's velocity plus a bounded pull to its position. Without a blend
  /// the arm settles at the via point first.
  void approach(const ReachPlan& plan);
  /// The gripper's distance from the target pose every 0.1 s of a move, as feedback (none without one).
  ArmMotions::OnCycle poseFeedback();
  /// The reach and the stage-1 setup planCombinedReach and the fallbacks plan with.
  ReachSettings reachSettings() const;
  /// reset/max_velocity for the shoulder and elbow, reset/max_wrist_velocity for the wrist (rad/s).
  std::vector<double> resetVelocities() const;
  /// reach/max_velocity for the shoulder and elbow, reach/max_wrist_velocity for the wrist (rad/s).
  std::vector<double> reachVelocities() const;
  /// Per-joint velocity limits: `arm` for s0 s1 e0 e1, `wrist` for w0 w1 w2 (chain order).
  std::vector<double> jointVelocityLimits(double arm, double wrist) const;
  /// The stage-1 set-up a reach plans its final segment with: from the start pose, the cruise for the plan's d*.
  Stage1Setup reachStage1Setup(const PlanAnswer& action);

  // ---- The ArmPort (arm_port.h): Baxter's limb and gripper ----
  double clock() override;
  void sleepUntil(double time) override;
  /// Throws SessionCancelled on a cancel, SessionAborted on a fault (disabled robot, stale joint states).
  void check() override;
  JointReading joints() override;
  void commandVelocities(const Eigen::VectorXd& qdot) override;
  void commandPositions(const Eigen::VectorXd& q) override;
  void setPositionSpeedRatio(double ratio) override;
  void gripperGo(double percent) override;
  double fingerDistance() override;
  double cruiseAngle(double from, double fingers_from, double stop_at) override;
  /// One of stages 1-3 or the reach's approach (the session names the others).
  void enterStage(PivotStage stage) override;
  void note(LogLevel level, const std::string& line) override;

  /// Waits for a service answer within `timeout`, checking every cycle; throws on no answer, and
  /// on an absent service unless `unavailable` is given (then set).
  template <typename Service>
  Service callService(ros::ServiceClient& client, const Service& request, double timeout, const std::string& what,
                      bool* unavailable = nullptr);
  /// The planner's velocity envelope for the grasp r `radius` (m); throws SessionAborted naming why
  /// there is none.
  VelocityEnvelope fetchEnvelope(double radius);
  /// Zero velocities for the stop hold, then position hold: the arm is never left moving.
  void stopArm();
  Eigen::Isometry3d lookup(const std::string& target, const std::string& source);
  void publishFeedback();

  ros::NodeHandle nh_;
  ExecutorSettings settings_;
  ArmKinematics kinematics_;
  /// The planner's table for the grasp in use (/pivot/velocity_envelope, fetched by useGrasp): stage 1
  /// is driven by its law. Empty until the first goal's start.
  VelocityEnvelope envelope_;
  BaxterArm arm_;
  ArmMotions motions_;
  PivotStages stages_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::ServiceClient measure_client_, plan_client_, observation_client_, envelope_client_;
  ros::Subscriber friction_sub_, angle_sub_;
  ros::Publisher grasp_pub_;  ///< /pivot/grasp, latched
  double envelope_radius_ = std::numeric_limits<double>::quiet_NaN();  ///< m, the r envelope_ is for
  std::mutex angles_mutex_;
  std::deque<AngleSample> angles_;  // detected tool angles, s of ros::Time
  /// Algorithm 1's loop, the friction state across goals and a kept observation.
  PivotSession session_;
  /// default_tolerance, default_max_attempts, grasp/measure as tuned while running: read per goal.
  ExecutorReconfigure reconfigure_;
  Server server_;

  std::mutex goal_mutex_;
  std::thread worker_;
  std::atomic<bool> busy_{false};
  GoalHandle active_;
  PivotGoal goal_msg_;  ///< the active goal (its target pose)

  // Owned by the goal thread.
  PivotFeedback feedback_;
  std::optional<Eigen::Isometry3d> target_;  ///< the active goal's target pose (base frame), once located
  /// This goal's grip() closed the fingers on the tool and nothing has opened them since.
  bool fingers_closed_ = false;
};

}  // namespace baxter_pivoting
