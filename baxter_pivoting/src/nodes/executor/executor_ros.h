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
#include "baxter_pivoting/execution/attempt_log.h"
#include "baxter_pivoting/execution/gripper_timing.h"
#include "baxter_pivoting/execution/joint_move.h"
#include "baxter_pivoting/execution/pivot_goal.h"
#include "baxter_pivoting/execution/pivot_session.h"
#include "baxter_pivoting/execution/plane_gravity.h"
#include "baxter_pivoting/execution/reach_fallback.h"
#include "baxter_pivoting/execution/reach_motion.h"
#include "baxter_pivoting/execution/stage1_profile.h"
#include "baxter_pivoting/execution/target_pose.h"
#include "executor_settings.h"

namespace baxter_pivoting {

/// The ROS adapter of the core PivotSession (execution/pivot_session.h), which runs Algorithm 1's
/// attempt loop: the action server, the service calls, tf and Baxter's topics behind the session's
/// ports, and stages 1-3 (stage 1's joint-velocity loop, the stop, the release and the re-grip).
class PivotExecutor : private PivotSessionPorts {
 public:
  using Server = actionlib::ActionServer<PivotAction>;
  using GoalHandle = Server::GoalHandle;

  PivotExecutor(ros::NodeHandle& nh, const ExecutorSettings& settings, ArmKinematics kinematics);
  ~PivotExecutor() override;

 private:
  /// One pivot's motion, fixed before stage 1 starts.
  struct PivotMotion {
    double angle = 0.0;  ///< rad, the tool's at the start
    double initial_velocity = 0.0;  ///< rad/s, the plan's theta_dot_0 (sign = direction)
    PivotPointVelocity velocity;
    Stage1Profile profile;
    double release_at = 0.0;  ///< s relative to the stop command
    double release_percent = 0.0;
    Eigen::Isometry3d tip_T_pivot = Eigen::Isometry3d::Identity();
    bool envelope_law = false;  ///< stage 1 by the envelope's law (stage1JointVelocities), else the fixed twist
    double arm_stop_duration = 0.0;  ///< s the stop takes (the envelope's check, else stage2/arm_stop_duration)
  };
  /// Stage 1's cruise in the closed grip, where the camera sees its slip: from the cruise's start
  /// to the fingers' first motion (the release command plus the gripper's latency, or the stop
  /// command), and the stop command. `from` zero: no cruise was timed.
  struct CruiseWindow {
    ros::Time from, fingers_from, stop_at;
  };
  struct Stage1Outcome {
    bool released = false;   ///< the release command went out during the cruise
    double twist_scale = 1.0;  ///< smallest fraction of the twist the limits allowed at full speed
    /// The last joint state of the cruise, split (none: no usable one).
    std::optional<PivotMotionShares> shares;
    /// rad/s from those joint velocities (Eq. 7: across + turn; NaN: none)
    double measured() const { return shares ? shares->across + shares->turn : std::numeric_limits<double>::quiet_NaN(); }
    CruiseWindow cruise;
  };
  struct Stage2Outcome {
    ros::Time stop;  ///< when the stop command went out
    Eigen::VectorXd hold;  ///< joints the arm holds while the tool turns
    std::vector<StopSample> samples;  ///< each new joint state during the stop (the deceleration)
  };

  void onGoal(GoalHandle gh);
  /// Keeps the detected tool angles of the last seconds (the tool's angle during the cruise).
  void onToolAngle(const ToolAngle::ConstPtr& msg);
  /// The tool's angle in the cruise `w` (cruiseAngle over the kept samples); NaN: none.
  double cruiseAngleOf(const CruiseWindow& w);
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
  /// `move` followed: in velocity mode (`velocity`: its velocity plus a bounded pull to its
  /// position, at the command rate) or in position mode (one waypoint per 10 ms cycle, as
  /// baxter_interface's move_to_joint_positions streams filtered targets), until `hand_over` s, or,
  /// when that is its duration or later, until the arm has settled at `to` (start_pose_tolerance).
  /// `what` names the move in aborts; with `pose_feedback` (and a target pose) the feedback gets
  /// the pose distance every 0.1 s.
  void followMove(const JointMove& move, double hand_over, const Eigen::VectorXd& to, bool velocity,
                  const std::string& what, bool pose_feedback);
  /// The reach and the stage-1 setup planCombinedReach and the fallbacks plan with.
  ReachSettings reachSettings() const;
  /// reset/max_velocity for the shoulder and elbow, reset/max_wrist_velocity for the wrist (rad/s).
  std::vector<double> resetVelocities() const;
  /// reach/max_velocity for the shoulder and elbow, reach/max_wrist_velocity for the wrist (rad/s).
  std::vector<double> reachVelocities() const;
  /// Per-joint velocity limits: `arm` for s0 s1 e0 e1, `wrist` for w0 w1 w2 (chain order).
  std::vector<double> jointVelocityLimits(double arm, double wrist) const;
  Stage1Setup reachStage1Setup(const PlanAnswer& action);
  /// When the stage-2 gripper command goes out (s from the stop command) to open the fingers from
  /// where they are to `finger_distance` (releaseCommandTime with the configured timing).
  double releaseAt(double finger_distance) const;
  /// The stage-1 cruise: the configured one, longer when the fingers need it to open in time.
  double stage1CruiseTime(double release_at) const;
  /// Stage 1's motion; with `reach`, the reach's final segment (its ramp, cruise and stop, as planned
  /// from its via point), else checked from the current joints.
  PivotMotion preparePivot(double angle, const PlanAnswer& action, const ReachPlan* reach = nullptr);
  /// Stage 1; with `reach`, blended: its approach's velocity added for the plan's blend_time.
  Stage1Outcome stage1Accelerate(const PivotMotion& motion, const ReachPlan* reach = nullptr);
  Stage2Outcome stage2Release(const PivotMotion& motion, bool released);
  void stage3Rotate(const PlanAnswer& action, const Stage2Outcome& stopped, double arm_stop_duration);
  /// Stage 1 by the envelope's law: the ramp, the stop time and the cruise checked on the model
  /// from the current joints (throws naming the binding limit).
  void prepareEnvelopeStage1(PivotMotion& m);
  /// The latest joint state's split (across + turn is Eq. 7's velocity); none when it predates
  /// `cruise_start` or is not finite.
  std::optional<PivotMotionShares> measuredCruiseShares(double angle, const Eigen::Isometry3d& tip_T_pivot,
                                                        const ros::Time& cruise_start) const;
  /// Eq. 7's equivalent velocity of one joint state (its velocities through the pivot Jacobian).
  double equivalentVelocity(const BaxterArm::JointSnapshot& joints, double angle,
                            const Eigen::Isometry3d& tip_T_pivot) const;
  /// The same joint state's velocities split across the tool, along it and the gripper's turn.
  PivotMotionShares motionShares(const BaxterArm::JointSnapshot& joints, double angle,
                                 const Eigen::Isometry3d& tip_T_pivot) const;
  /// A smooth joint move to `to` from where the arm is, followed in position mode (in velocity mode
  /// with moves_in_velocity_mode) until it settles there (followMove), then held.
  void moveJoints(const Eigen::VectorXd& to, const std::vector<double>& max_velocities, double max_acceleration,
                  const std::string& what, bool pose_feedback);

  /// Throws SessionCancelled on a cancel, SessionAborted on a fault (disabled robot, stale joint states).
  void checkCancelAndFaults();
  /// Waits `seconds` while holding the arm at `hold` in position mode, checking every cycle.
  void holdFor(const Eigen::VectorXd& hold, double seconds);
  /// Waits for a service answer within `timeout`, checking every cycle; throws on no answer, and
  /// on an absent service unless `unavailable` is given (then set).
  template <typename Service>
  Service callService(ros::ServiceClient& client, const Service& request, double timeout, const std::string& what,
                      bool* unavailable = nullptr);
  /// The current joint positions (throws when none are fresh).
  Eigen::VectorXd currentJoints();
  /// Zero velocities for the stop hold, then position hold: the arm is never left moving.
  void stopArm();
  Eigen::Isometry3d lookup(const std::string& target, const std::string& source);
  /// One of stages 1-3 or the reach's approach (the session names the others).
  void setStage(PivotStage stage) { session_.enterStage(stage); }
  void publishFeedback();
  double fingerDistanceNow() const;
  /// A number in a message: `precision` significant digits.
  static std::string fmt(double x, int precision = 4);

  ros::NodeHandle nh_;
  ExecutorSettings settings_;
  ArmKinematics kinematics_;
  /// /pivot/envelope/* (config/robot.yaml), the planner's table; empty when disabled: then the fixed
  /// twist and stage1/max_initial_velocity.
  VelocityEnvelope envelope_;
  Stage1Setup stage1_setup_;
  BaxterArm arm_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::ServiceClient measure_client_, plan_client_, observation_client_;
  ros::Subscriber friction_sub_, angle_sub_;
  std::mutex angles_mutex_;
  std::deque<AngleSample> angles_;  // detected tool angles, s of ros::Time
  /// Algorithm 1's loop, the friction state across goals and a kept observation.
  PivotSession session_;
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
