// Algorithm 1 of Cruciani & Smith for one goal, without ROS: an explicit state machine (as
// move_base names its states) that measures, plans, pivots, observes and estimates until the tool
// is within tolerance or no attempts are left. It talks to the world only through
// PivotSessionPorts; the executor node implements them on Baxter's interface (and drives stages
// 1-3 itself), a gtest with fakes on a simulated clock.
//
//   kStartup ──► kResetting (at the start pose) | kMeasuring (a combined reach starts where the arm is)
//   kResetting / kReaching ──► kMeasuring ──(within tolerance)──► kCorrecting (target pose) | kDone
//   kMeasuring ──► kPlanning ──► kPivoting ──► kObserving ──► kEstimating
//   kPivoting ──(combining infeasible, may fall back)──► kReaching | kResetting (the same attempt again)
//   kEstimating ──(reached)──► kCorrecting | kDone; (attempts left) ──► kMeasuring | kReaching | kResetting
//   any port may throw SessionCancelled / SessionAborted: kDone, the message naming the stage.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "baxter_pivoting/dynamics/release_model.h"
#include "baxter_pivoting/estimator/friction_observation.h"
#include "baxter_pivoting/execution/algorithm1.h"
#include "baxter_pivoting/execution/attempt_log.h"
#include "baxter_pivoting/execution/grasp_belief.h"
#include "baxter_pivoting/execution/gripper_mapping.h"
#include "baxter_pivoting/execution/pivot_goal.h"
#include "baxter_pivoting/execution/reach_fallback.h"
#include "baxter_pivoting/execution/session_types.h"
#include "baxter_pivoting/kinematics/pose_ik.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"
#include "baxter_pivoting/planner/pivot_planner.h"

namespace baxter_pivoting {

/// How a goal treats its target pose: one value instead of the four flags (has a pose, may fall
/// back, combined, which fallback).
enum class ReachStrategy {
  kNone,              ///< no target pose: pivot at the start pose
  kMustCombine,       ///< stage 1 is the reach's final segment, or the goal aborts (REACH_MUST_COMBINE)
  kCombineOrFallBack, ///< combined while it is feasible, else a fallback order (REACH_MAY_FALL_BACK)
  kReachThenPivot,    ///< fallen back: to the pose, pivot there
  kPivotThenReach,    ///< fallen back: pivot at the start pose, then to the pose
  kInfeasible,        ///< combining proved infeasible and no fallback runs: the goal aborts
};
inline bool hasTargetPose(ReachStrategy s) { return s != ReachStrategy::kNone; }
inline bool isCombined(ReachStrategy s) {
  return s == ReachStrategy::kMustCombine || s == ReachStrategy::kCombineOrFallBack;
}
/// The result's `fallback` words ("reach then pivot", "pivot then reach", "").
std::string fallbackName(ReachStrategy s);

/// The states of the session's machine.
enum class SessionState {
  kStartup,     ///< robot, gripper and helpers ready; a kept observation delivered; the target pose located
  kResetting,   ///< back to the start pose (before the first attempt, between attempts)
  kReaching,    ///< onto the target pose's joints (reach then pivot)
  kMeasuring,   ///< the tool's angle before a pivot
  kPlanning,    ///< gravity in the pivot plane, the plan (identification probes, the checks)
  kPivoting,    ///< stages 1-3 as one port call (with a combined reach: the reach too)
  kObserving,   ///< the tool's angle after the pivot, then the fingers closed on it
  kEstimating,  ///< the observation to the estimator; the attempt recorded
  kCorrecting,  ///< reached, with a target pose: the gripper moved onto the pose, its error checked
  kDone,
};
const char* stateName(SessionState state);

/// A measure_angle answer.
struct AngleMeasurement {
  bool success = false;
  double angle = 0.0;   ///< rad
  std::string message;  ///< the tag node's reason when it failed
  GraspOffsetReading grasp;  ///< r from the tag's place on the tool (not measured: its reason)
};

/// The estimator's answer to an observation.
struct EstimateAnswer {
  enum Status { kAccepted, kUnavailable, kRefused };
  Status status = kUnavailable;
  std::string message;  ///< kUnavailable: what is missing; kRefused: the estimator's reason
  double mu = 0.0, xi = 0.0;
  bool identified = false;
  unsigned observations_used = 0;
};

/// The feedback the session publishes (the node adds pose_distance during its moves).
struct SessionFeedback {
  unsigned attempt = 0;
  PivotStage stage = PivotStage::kStartup;
  double current_angle = 0.0;
  double initial_velocity = 0.0;
  double finger_distance = 0.0;
  double mu = 0.0, xi = 0.0;
  double pose_distance;  ///< m; NaN: not the session's (the node's moves report it)
  SessionFeedback();
};

/// The world as the session sees it. Every call may throw SessionCancelled or SessionAborted (a
/// fault: the robot disabled, a node silent); a port that waits checks for both every cycle
/// (PivotSession::throwIfCancelled for the cancel; the session also checks it between states).
struct PivotSessionPorts {
  virtual ~PivotSessionPorts() = default;
  /// s on a monotonic clock (the stage log).
  virtual double now() = 0;
  virtual void log(LogLevel level, const std::string& line) = 0;
  virtual void publish(const SessionFeedback& feedback) = 0;

  /// The robot enabled and reporting, the gripper calibrated and configured, the helper services there.
  virtual void prepare() = 0;
  /// The goal's target pose in the robot's base frame (throws SessionAborted on an unknown frame).
  virtual Eigen::Isometry3d locateTarget() = 0;
  virtual AngleMeasurement measure() = 0;
  /// In-plane gravity of the pivot plane: at the start pose (nullptr), or with the gripper at `target`.
  virtual InPlaneGravity gravity(const Eigen::Isometry3d* target) = 0;
  virtual PlanAnswer plan(const PlanRequest& request) = 0;
  /// Stages 1-3 from `angle` (rad); with `combined_target`, stage 1 as the final segment of a reach
  /// to it (throws CombineInfeasible before anything moves when it cannot be).
  virtual ExecutedPivot executePivot(double angle, const PlanAnswer& plan, const Eigen::Isometry3d* combined_target) = 0;
  /// Both fallback orders planned on the model from where the arm is: {reach then pivot, pivot then reach}.
  virtual std::pair<FallbackOption, FallbackOption> planFallbacks(double angle, const PlanAnswer& plan,
                                                                  const Eigen::Isometry3d& target) = 0;
  /// The fingers closed on the tool (and the wait for them).
  virtual void grip() = 0;
  /// Grip, then the smooth joint move to the start pose.
  virtual void resetToStart() = 0;
  /// The joint move onto `joints` (rad) at the reach's limits; `regrip`: grip first, else only
  /// when the fingers are not closed on the tool.
  virtual void moveToJoints(const Eigen::VectorXd& joints, bool regrip) = 0;
  /// The gripper's pose error from `target` now.
  virtual PoseError poseError(const Eigen::Isometry3d& target) = 0;
  /// Inverse kinematics of `target` from the current joints.
  virtual IkSolution solveIk(const Eigen::Isometry3d& target) = 0;
  virtual EstimateAnswer addObservation(const FrictionObservation& observation) = 0;
  /// The gripper's rests on the tool (reported position, force) since the last call: where the
  /// force rises is d0 (GraspBelief). None from a gripper that reports no force.
  virtual std::vector<ContactSample> takeContactSamples() = 0;
  /// The grasp the next pivots are planned and driven with (stage 1's lever is r), at each goal's
  /// start and each time it or what is known of it changes: the node publishes it (/pivot/grasp) and
  /// returns the velocity envelope for it (the planner's table for that r).
  virtual VelocityEnvelope useGrasp(const GraspState& grasp) = 0;
};

struct PivotSessionSettings {
  double min_target = 0.0;          ///< rad, limits/min_target (planningStartAngle)
  std::string plan_method;
  bool vary_finger_distance = false;    ///< identification/vary_finger_distance
  bool closest_if_unreachable = false;  ///< identification/closest_if_unreachable
  double max_probability_loss = 0.0;    ///< identification/max_probability_loss
  double max_contact_loss = 0.0;        ///< identification/max_contact_loss
  GripperMapping gripper;
  /// rad/s, stage1/max_initial_velocity: the cap on theta_dot_0 without an envelope.
  double max_initial_velocity = 0.0;
  /// The velocity envelope of the start pose (empty: none; then the cap above).
  VelocityEnvelope envelope;
  double reach_correct_position = 0.0, reach_correct_orientation = 0.0;      ///< reach/correct_*
  double reach_position_tolerance = 0.0, reach_orientation_tolerance = 0.0;  ///< reach/*_tolerance
  /// How the measured grasp is trusted (grasp/*); with measure_grasp false the configured tool
  /// is used whatever the tag and the gripper say.
  GraspBeliefConfig grasp;
  bool measure_grasp = true;
};

struct SessionGoal {
  ResolvedGoal goal;  ///< valid, defaults filled in
  ReachStrategy reach = ReachStrategy::kNone;  ///< kNone, kMustCombine or kCombineOrFallBack
};

struct SessionOutcome {
  enum End { kSucceeded, kAborted, kPreempted };
  End end = kAborted;
  std::string message;
  std::vector<AttemptEntry> attempts;  ///< one per executed pivot
  double final_angle = 0.0;            ///< rad; NaN after a lost tool
  // With a target pose:
  std::optional<Eigen::Isometry3d> target;  ///< in the base frame, once located
  bool combined = false;
  std::string reach_limit;  ///< why combining was infeasible
  std::string fallback;     ///< the order that ran instead
  double pose_position_error, pose_orientation_error;  ///< NaN until the final check
  SessionOutcome();
};

class PivotSession {
 public:
  PivotSession(PivotSessionPorts& ports, PivotSessionSettings settings);

  /// A new goal (call before run(), e.g. when it is accepted): clears the previous goal's state
  /// and any cancel.
  void begin(const SessionGoal& goal);
  /// Runs the goal begun to its end on the caller's thread.
  SessionOutcome run();

  // Thread-safe, from any thread:
  /// The goal is to stop at the next check; the result names the stage this arrived in.
  void cancel();
  bool cancelRequested() const;
  /// Throws SessionCancelled when a cancel was requested.
  void throwIfCancelled() const;
  /// The node's stages within kPivoting (stage 1-3, the reach's approach): feedback, the stage log.
  void enterStage(PivotStage stage);
  /// "attempt N, <stage>".
  std::string status() const;
  /// A friction estimate was published (resting on `observations_used` observations).
  void estimatePublished(double mu, double xi, bool identified, unsigned observations_used);
  /// Whether observations are kept for the estimator (it was unavailable).
  bool hasKeptObservation() const;
  /// The grasp in use (goal thread).
  const GraspState& grasp() const { return grasp_.state(); }
  /// grasp/measure changed between goals (no goal running; the executor's dynamic_reconfigure).
  /// Off, the next goal plans and drives with the configured tool again: what was measured is
  /// forgotten, and the node hears of the configured grasp at that goal's start (useGrasp). On,
  /// the gripper's rests while off are dropped (ports' takeContactSamples, from the caller's
  /// thread) and measurements are used from the next goal's first one.
  void setMeasureGrasp(bool measure);

  SessionState state() const { return state_; }
  /// "measuring 0.05 s, planning 0.02 s, ...; total T s": the stages in the order this goal ran them.
  std::string stageTimes() const;
  const SessionFeedback& feedback() const { return feedback_; }

 private:
  SessionState step(SessionState state);
  SessionState startup();
  SessionState measuring();
  SessionState planning();
  SessionState pivoting();
  SessionState observing();
  SessionState estimating();
  SessionState correcting();
  /// The tag's and the gripper's news of the grasp; a changed grasp goes to the node (useGrasp).
  void updateGrasp(const GraspOffsetReading* reading);
  void logGraspNote();
  /// At a goal's start: the grasp believed now to the node (useGrasp: its envelope), the configured
  /// one after setMeasureGrasp(false) forgot a measured one.
  void startGrasp();
  /// After a missed attempt with attempts left: where the next one starts.
  SessionState nextAttempt();
  /// Combining infeasible: the fallback order, or the abort.
  SessionState fallBack(const std::string& why);
  PlanAnswer plan(double angle, const InPlaneGravity& gravity, const std::vector<double>& tried);
  PlanAnswer requestPlan(double angle, const InPlaneGravity& gravity, const std::vector<double>& away_from,
                         bool closest);
  /// The kept observations to the estimator, oldest first (at a goal's start).
  void deliverKept();
  void accepted(const EstimateAnswer& estimate, double finger_distance);
  void recordPending();
  void publishFeedback() { ports_.publish(feedback_); }
  SessionOutcome finish(SessionOutcome::End end, const std::string& message);
  std::string stageNow() const;
  void info(const std::string& line) { ports_.log(LogLevel::kInfo, line); }

  PivotSessionPorts& ports_;
  PivotSessionSettings settings_;

  // The goal (goal thread).
  SessionGoal goal_;
  SessionState state_ = SessionState::kDone;
  ReachStrategy reach_ = ReachStrategy::kNone;
  std::optional<Eigen::Isometry3d> target_;
  Eigen::VectorXd target_joints_;  ///< where the last reach plan comes to rest (empty: none yet)
  unsigned attempt_ = 1;
  bool reached_ = false;
  std::vector<AttemptEntry> log_;
  std::vector<double> tried_;  ///< finger distances of this goal's attempts (identification)
  double angle_;               ///< rad, the latest measured tool angle
  // The attempt under way.
  InPlaneGravity gravity_;
  PlanAnswer plan_;
  ExecutedPivot executed_;
  std::optional<AttemptEntry> pending_;  ///< executed, not yet recorded
  std::string reach_limit_;
  double pose_position_error_, pose_orientation_error_;
  std::string delivered_note_;  ///< what happened to a kept observation at this goal's start
  SessionFeedback feedback_;
  std::vector<std::pair<std::string, double>> stage_log_;
  GraspBelief grasp_;           ///< across goals: the tool stays in the fingers between them
  GraspState plan_grasp_;       ///< the grasp the attempt under way was planned with
  std::string grasp_note_;      ///< the last note logged (each logged once)
  std::string published_grasp_; ///< the message of the grasp last handed to useGrasp
  bool grasp_reset_ = false;    ///< setMeasureGrasp(false) forgot a grasp: the node hears at startup

  // Shared with other threads.
  mutable std::mutex mutex_;
  bool cancel_ = false;
  std::string stage_name_;
  std::string cancelled_during_;
  unsigned status_attempt_ = 1;

  mutable std::mutex friction_mutex_;
  double mu_ = 0.0, xi_ = 0.0;
  bool identified_ = false;          ///< the latest estimate fixes both mu and xi from data
  EstimateDistances estimate_distances_;  ///< across goals (identification)
  /// Executed pivots' observations the estimator was not there for, oldest first: delivered at the
  /// next goal's start.
  std::vector<FrictionObservation> kept_;
};

}  // namespace baxter_pivoting
