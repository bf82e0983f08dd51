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
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "baxter_arm.h"
#include "baxter_pivoting/FrictionEstimate.h"
#include "baxter_pivoting/PlanPivot.h"
#include "baxter_pivoting/PivotAction.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/execution/pivot_execution.h"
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

  void onGoal(GoalHandle gh);
  void onCancel(GoalHandle gh);
  void onFriction(const FrictionEstimate::ConstPtr& msg);
  void runGoal(GoalHandle gh, ResolvedGoal goal);

  // One attempt's stages; each throws Preempted or Aborted.
  double measureAngle();
  PlaneGravity gravityInPivotFrame();
  /// The action for this attempt; `tried` = this goal's finger distances so far (identification).
  PlanPivot::Response plan(double angle, const ResolvedGoal& goal, const PlaneGravity& gravity,
                           const std::vector<double>& tried);
  /// One /pivot/plan call (throws only when the planner does not answer).
  PlanPivot::Response requestPlan(double angle, const ResolvedGoal& goal, const PlaneGravity& gravity,
                                  const std::vector<double>& explore_away_from);
  /// Stages 1-3; returns the initial angular velocity delivered at full speed (rad/s): measured
  /// from the joint velocities before the stop, else the commanded one.
  double executePivot(double angle, const PlanPivot::Response& action);
  /// Eq. 7 from the latest joint state (NaN when it predates `cruise_start` or is not finite).
  double measuredInitialVelocity(double angle, const Eigen::Isometry3d& tip_T_pivot,
                                 const ros::Time& cruise_start) const;
  FrictionEstimate addObservation(double start, const PlanPivot::Response& action, const PlaneGravity& gravity,
                                  double observed);
  void returnToStart();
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
  void publishFeedback();
  double fingerDistanceNow() const;

  ros::NodeHandle nh_;
  ExecutorSettings settings_;
  ArmKinematics kinematics_;
  BaxterArm arm_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::ServiceClient measure_client_, plan_client_, observation_client_;
  ros::Subscriber friction_sub_;
  Server server_;

  std::mutex goal_mutex_;
  std::thread worker_;
  std::atomic<bool> busy_{false};
  std::atomic<bool> cancel_requested_{false};
  GoalHandle active_;
  std::string active_status_;  ///< "attempt N, <stage>", for the rejection of a second goal

  // Feedback state, owned by the goal thread.
  PivotFeedback feedback_;
  std::mutex friction_mutex_;
  double mu_ = 0.0, xi_ = 0.0;
  bool identified_ = false;  ///< the latest estimate fixes both mu and xi from data
};

}  // namespace baxter_pivoting
