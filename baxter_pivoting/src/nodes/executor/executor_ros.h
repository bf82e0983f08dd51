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
#include "baxter_pivoting/MeasureAngle.h"
#include "baxter_pivoting/PlanPivot.h"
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
#include "baxter_pivoting/execution/plane_gravity.h"
#include "baxter_pivoting/execution/reach_fallback.h"
#include "baxter_pivoting/execution/reach_motion.h"
#include "baxter_pivoting/execution/stage1_profile.h"
#include "baxter_pivoting/execution/target_pose.h"
#include "executor_settings.h"

namespace baxter_pivoting {

class PivotExecutor {
 public:
  using Server = actionlib::ActionServer<PivotAction>;
  using GoalHandle = Server::GoalHandle;

  PivotExecutor(ros::NodeHandle& nh, const ExecutorSettings& settings, ArmKinematics kinematics);
  ~PivotExecutor();

 private:
  // Thrown inside a goal: the goal ends preempted or aborted, after the arm is made safe.
  struct Preempted {};
  struct Aborted {
    std::string message;
  };
  // Thrown before anything moves when stage 1 cannot be the reach's final segment.
  struct CombineInfeasible {
    std::string reason;
  };

  /// One goal's bookkeeping, owned by its thread.
  struct GoalRun {
    GoalRun(ResolvedGoal g, std::string label) : goal(std::move(g)), log(std::move(label)) {}
    ResolvedGoal goal;
    AttemptLog log;
    PivotResult result;
    double angle = std::numeric_limits<double>::quiet_NaN();  ///< latest measured tool angle, rad
    std::vector<double> tried;  ///< finger distances of this goal's attempts (identification)
    // A goal with a target pose (reach_motion.h).
    bool reach = false;          ///< the goal has a target pose
    bool may_fall_back = false;  ///< REACH_MAY_FALL_BACK
    bool combined = false;       ///< stage 1 is the reach's final segment (else: the fallback)
    ReachFallback fallback = ReachFallback::kNone;  ///< the order that runs when not combined
    Eigen::Isometry3d base_T_target = Eigen::Isometry3d::Identity();  ///< the gripper's target pose
    Eigen::VectorXd target_joints;  ///< rad, where the last reach plan comes to rest (empty: none yet)
  };
  enum class End { kSucceeded, kAborted, kPreempted };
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
  /// What stages 1-3 did, for the observation.
  struct ExecutedPivot {
    double initial_velocity = 0.0;   ///< rad/s the arm delivered
    /// The stop for the observation: its deceleration (rad/s^2, measured, else the release model's)
    /// and the split of theta_dot_0 at the stop command (measured with the velocity, else the
    /// envelope's; both 0 with release/stop_split false).
    StopProfile stop;
    CruiseWindow cruise;  ///< Stage1Outcome's
  };

  void onGoal(GoalHandle gh);
  /// Keeps the detected tool angles of the last seconds (the tool's angle during the cruise).
  void onToolAngle(const ToolAngle::ConstPtr& msg);
  /// The tool's angle in the cruise of `pivot` (cruiseAngle over the kept samples); NaN: none.
  double cruiseAngleOf(const ExecutedPivot& pivot);
  void onCancel(GoalHandle gh);
  void onFriction(const FrictionEstimate::ConstPtr& msg);

  // Algorithm 1: wait for the robot, return to the start pose, attempts until the target is
  // reached or none are left, then the result. Each throws Preempted or Aborted.
  void runGoal(GoalHandle gh, ResolvedGoal goal, PivotGoal msg);
  /// The robot enabled and reporting, the gripper calibrated and configured.
  void waitForRobot();
  /// Calibrates the gripper unless it reports calibrated, within timeouts/gripper.
  void calibrateGripper();
  /// Waits for /pivot/measure_angle, /pivot/plan and /pivot/add_observation (throws Aborted naming one
  /// still missing after its call timeout).
  void waitForHelpers();
  /// Measure, plan, pivot (stages 1-3), observe, estimate; true when the target is reached.
  bool runAttempt(unsigned attempt, GoalRun& run);
  /// The arm made safe unless the goal succeeded; the records written; the goal's end sent.
  void finishGoal(GoalHandle& gh, End end, const std::string& message, GoalRun& run);

  /// One measure_angle call (throws only when the tag node does not answer).
  MeasureAngle::Response requestMeasurement();
  /// The tool's angle before a pivot (throws Aborted when it cannot be measured).
  double measureAngle();
  /// The tool's angle after a pivot: a tag no longer seen is a lost tool.
  double observeAfterPivot();
  /// Observing and estimating: fills the entry's observed angle, reached, mu and xi.
  void observeAndEstimate(const PlanPivot::Response& executed, const StopProfile& stop, const InPlaneGravity& gravity,
                          AttemptEntry& entry, GoalRun& run);
  void recordAttempt(const AttemptEntry& entry, GoalRun& run);
  InPlaneGravity gravityInPivotFrame();
  /// The action for this attempt; `tried` = the finger distances to vary away from while the
  /// estimate is unidentified: this goal's so far and those the estimate rests on.
  /// `at_start_pose`: the plan is checked against the velocity envelope (computed for the start
  /// pose); a combined reach checks stage 1 at the target pose instead.
  /// `attempts_left`: this one included (the plan's max_steps).
  PlanPivot::Response plan(double angle, const ResolvedGoal& goal, const InPlaneGravity& gravity,
                           const std::vector<double>& tried, bool at_start_pose, unsigned attempts_left);
  /// One /pivot/plan call (throws only when the planner does not answer).
  PlanPivot::Response requestPlan(double angle, const ResolvedGoal& goal, const InPlaneGravity& gravity,
                                  const std::vector<double>& explore_away_from, bool closest_if_unreachable,
                                  unsigned attempts_left);
  /// Stages 1-3; returns the initial angular velocity delivered (deliveredInitialVelocity) and
  /// the stop's deceleration (reportedStopDeceleration).
  ExecutedPivot executePivot(double angle, const PlanPivot::Response& action, GoalRun& run);
  /// The goal's target pose in the base frame (throws Aborted on an unknown frame).
  Eigen::Isometry3d targetInBase(const geometry_msgs::PoseStamped& pose);
  /// Plans the reach whose final segment is this pivot's stage 1 (throws CombineInfeasible naming
  /// the limit; nothing has moved yet).
  ReachPlan planCombinedReach(double angle, const PlanPivot::Response& action, GoalRun& run);
  /// The reach's approach up to where its final segment starts (blend_time before its end), in
  /// velocity mode: the trajectory's velocity plus a bounded pull to its position. Without a blend
  /// the arm settles at the via point first.
  void approach(const ReachPlan& plan, const GoalRun& run);
  /// `move` followed: in velocity mode (`velocity`: its velocity plus a bounded pull to its
  /// position, at the command rate) or in position mode (one waypoint per 10 ms cycle, as
  /// baxter_interface's move_to_joint_positions streams filtered targets), until `hand_over` s, or,
  /// when that is its duration or later, until the arm has settled at `to` (start_pose_tolerance).
  /// `what` names the move in aborts; `run` (when it has a target pose) gets the feedback's pose
  /// distance every 0.1 s.
  void followMove(const JointMove& move, double hand_over, const Eigen::VectorXd& to, bool velocity,
                  const std::string& what, const GoalRun* run);
  /// The reach and the stage-1 setup planCombinedReach and the fallbacks plan with.
  ReachSettings reachSettings() const;
  /// reset/max_velocity for the shoulder and elbow, reset/max_wrist_velocity for the wrist (rad/s).
  std::vector<double> resetVelocities() const;
  /// reach/max_velocity for the shoulder and elbow, reach/max_wrist_velocity for the wrist (rad/s).
  std::vector<double> reachVelocities() const;
  /// Per-joint velocity limits: `arm` for s0 s1 e0 e1, `wrist` for w0 w1 w2 (chain order).
  std::vector<double> jointVelocityLimits(double arm, double wrist) const;
  Stage1Setup reachStage1Setup(const PlanPivot::Response& action);
  /// After combining proved infeasible (`why`): reach then pivot or pivot then reach, whichever can
  /// run with the shorter moves (reach_fallback.h chooseFallback), the arm moved to where the pivot
  /// happens; throws Aborted naming both problems when neither can.
  void fallBack(double angle, const PlanPivot::Response& action, const std::string& why, GoalRun& run);
  /// Between the attempts of a goal: back to where the next pivot starts (nothing when combined:
  /// each reach starts where the arm is; the pose with reach then pivot; else the start pose).
  void prepareNextAttempt(GoalRun& run);
  /// Reach then pivot: grip, then the joint move onto run.target_joints (feedback STAGE_REACHING).
  void reachTargetPose(GoalRun& run);
  /// The joint move onto run.target_joints at the reach's limits (reach/*).
  void moveToTargetJoints(GoalRun& run);
  /// After the attempts: the gripper moved to (or corrected onto) the target pose, the pose error
  /// in the result (throws Aborted when the pose is not reached).
  void finishReach(GoalRun& run);
  /// The stage-1 cruise: the configured one, longer when the fingers need it to open in time.
  /// When the stage-2 gripper command goes out (s from the stop command) to open the fingers from
  /// where they are to `finger_distance` (releaseCommandTime with the configured timing).
  double releaseAt(double finger_distance) const;
  double stage1CruiseTime(double release_at) const;
  /// In-plane gravity with the pivot frame at `base_T_pivot`.
  InPlaneGravity gravityAt(const Eigen::Isometry3d& base_T_pivot) const;
  /// Stage 1's motion; with `reach`, the reach's final segment (its ramp, cruise and stop, as planned
  /// from its via point), else checked from the current joints.
  PivotMotion preparePivot(double angle, const PlanPivot::Response& action, const ReachPlan* reach = nullptr);
  /// Stage 1; with `reach`, blended: its approach's velocity added for the plan's blend_time.
  Stage1Outcome stage1Accelerate(const PivotMotion& motion, const ReachPlan* reach = nullptr);
  Stage2Outcome stage2Release(const PivotMotion& motion, bool released);
  void stage3Rotate(const PlanPivot::Response& action, const Stage2Outcome& stopped, double arm_stop_duration);
  /// Stage 1 by the envelope's law: the ramp, the stop time and the cruise checked on the model
  /// from the current joints (throws Aborted naming the binding limit).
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
  FrictionEstimate addObservation(double start, const PlanPivot::Response& action, const StopProfile& stop,
                                  const InPlaneGravity& gravity, double observed);
  void returnToStart();
  /// A smooth joint move to `to` from where the arm is, followed in position mode (in velocity mode
  /// with moves_in_velocity_mode) until it settles there (followMove), then held.
  void moveJoints(const Eigen::VectorXd& to, const std::vector<double>& max_velocities, double max_acceleration,
                  const std::string& what,
                  const GoalRun* run);
  void grip();

  /// Throws Preempted on a cancel, Aborted on a fault (disabled robot, stale joint states).
  void checkCancelAndFaults();
  /// Waits `seconds` while holding the arm at `hold` in position mode, checking every cycle.
  void holdFor(const Eigen::VectorXd& hold, double seconds);
  /// Waits for a service answer within `timeout`, checking every cycle; throws on no answer.
  template <typename Service>
  Service callService(ros::ServiceClient& client, const Service& request, double timeout, const std::string& what);
  /// The current joint positions (throws Aborted when none are fresh).
  Eigen::VectorXd currentJoints();
  /// Zero velocities for the stop hold, then position hold: the arm is never left moving.
  void stopArm();
  Eigen::Isometry3d lookup(const std::string& target, const std::string& source);

  void setStage(uint8_t stage);
  /// "measuring 0.05 s, planning 0.02 s, ...": the stages in the order the goal ran them.
  std::string stageTimes() const;
  void publishFeedback();
  double fingerDistanceNow() const;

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
  Server server_;

  std::mutex goal_mutex_;
  std::thread worker_;
  std::atomic<bool> busy_{false};
  std::atomic<bool> cancel_requested_{false};
  GoalHandle active_;
  std::string active_status_;  ///< "attempt N, <stage>", for the rejection of a second goal
  std::string active_stage_;   ///< the stage's name, under goal_mutex_
  std::string cancelled_during_;  ///< the stage a cancel arrived in (empty: none)

  // Feedback state, owned by the goal thread.
  PivotFeedback feedback_;
  /// Each stage the goal entered and when (wall time), for the log line of where its time went.
  std::vector<std::pair<std::string, ros::WallTime>> stage_log_;
  /// This goal's grip() closed the fingers on the tool and nothing has opened them since.
  bool fingers_closed_ = false;
  std::mutex friction_mutex_;
  double mu_ = 0.0, xi_ = 0.0;
  bool identified_ = false;  ///< the latest estimate fixes both mu and xi from data
  /// The finger distances the latest estimate rests on, across goals (identification).
  EstimateDistances estimate_distances_;
};

}  // namespace baxter_pivoting
