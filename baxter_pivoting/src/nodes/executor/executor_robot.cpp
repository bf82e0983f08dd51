// The executor node's robot side: what drives Baxter for the session's ports (executor_ros.cpp has
// the ROS side, executor_reach.cpp the reach). The start-up checks (the robot, the gripper's
// calibration); stages 1-3 and the joint moves, which the core runs (execution/pivot_stages.h,
// arm_motions.h) on this node's ArmPort: Baxter's joint and gripper topics. Every wait checks for a
// cancel and for faults each command cycle (check()).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "baxter_pivoting/util/format.h"
#include "executor_ros.h"

namespace baxter_pivoting {

// ---- Start-up ---------------------------------------------------------------------------------------
void PivotExecutor::prepare() {
  // The robot must be enabled and reporting before anything moves.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(settings_.timeouts.robot_state);
  std::string why;
  // A goal right after start-up may come before the gripper's command topic is connected (a
  // command sent then would be lost) or before its first state (calibration and the echo of a
  // command are read from it).
  while (!arm_.enabled(&why) || arm_.jointStateAge() > settings_.timeouts.joint_states || !arm_.gripperKnown() ||
         !arm_.gripperStateKnown() || !arm_.gripperCommandConnected()) {
    session_.throwIfCancelled();
    if (ros::WallTime::now() > deadline) {
      if (!arm_.enabled(&why)) throw SessionAborted{why};
      const std::string gripper = "/robot/end_effector/" + settings_.side + "_gripper";
      if (!arm_.gripperKnown()) throw SessionAborted{"no state or properties from " + gripper};
      if (!arm_.gripperStateKnown()) throw SessionAborted{"no state from " + gripper + "/state"};
      if (!arm_.gripperCommandConnected()) throw SessionAborted{"nothing subscribes to " + gripper + "/command"};
      throw SessionAborted{"no joint states on /robot/joint_states for the " + settings_.side + " arm"};
    }
    ros::WallDuration(0.01).sleep();
  }
  calibrateGripper();
  // The release timing assumes the configured finger speed (baxter_interface's default is 50 %).
  arm_.gripperConfigureVelocity(settings_.gripper_velocity);
  waitForHelpers();
  // Each goal drives stage 1 by the planner's current table (a respawned planner may have new
  // parameters): the session's useGrasp at its start fetches it again.
  envelope_radius_ = std::numeric_limits<double>::quiet_NaN();
}

void PivotExecutor::calibrateGripper() {
  // Position commands are ignored until the gripper is calibrated (Baxter SDK). As
  // baxter_interface's Gripper.calibrate(): clear an error (reset), send calibrate, and wait until
  // the state says calibrated and ready, however long the calibration takes, within
  // timeouts/gripper. A command can still be lost or ignored (a wrong id before the state
  // arrived): calibrate is sent again while the state does not echo it; an echoed calibration is
  // not restarted (each calibrate starts it over), unless the gripper then reports an error.
  constexpr double kResendAfter = 0.5;  // s without an echo, or with an error after one
  if (arm_.gripperCalibrated() && !arm_.gripperError()) return;
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(settings_.timeouts.gripper);
  uint32_t sequence = 0;
  int sent = 0, errors = 0;
  ros::WallTime sent_at;
  while (!arm_.gripperCalibrated() || !arm_.gripperReady() || arm_.gripperError()) {
    check();
    const ros::WallTime now = ros::WallTime::now();
    const bool echoed = sent > 0 && arm_.gripperHandled(EndEffectorCommand::CMD_CALIBRATE, sequence);
    const bool error = arm_.gripperError();
    if (now > until) {
      throw SessionAborted{"the gripper did not report calibrated and ready within " + formatShort(settings_.timeouts.gripper) +
                           " s (timeouts/gripper) of calibrate, sent " + formatNumber(sent) + " time(s); " +
                           (echoed ? "its state echoed the command" : "its state never echoed the command") +
                           (errors > 0 ? "; it reported an error " + formatNumber(errors) + " time(s)" : std::string())};
    }
    // Calibrated but not ready yet (finishing the calibration): only wait.
    const bool needs_calibrate = !arm_.gripperCalibrated() || error;
    const bool resend = sent == 0 || ((now - sent_at).toSec() > kResendAfter && (!echoed || error));
    if (needs_calibrate && resend) {
      if (error) {
        arm_.gripperReset();
        ++errors;
      }
      sequence = arm_.gripperCalibrate();
      sent_at = now;
      ++sent;
    }
    ros::WallDuration(0.01).sleep();
  }
}

// ---- Stages 1-3 (execution/pivot_stages.h) ----------------------------------------------------------
ExecutedPivot PivotExecutor::executePivot(double angle, const PlanAnswer& action, const Eigen::Isometry3d* target) {
  ReachPlan reach;
  if (target) reach = planCombinedReach(angle, action, *target);
  const ReachPlan* combined = target ? &reach : nullptr;
  const PivotStages::Motion motion = stages_.prepare(angle, action, lookup(settings_.tip_link, settings_.pivot_frame), combined);
  if (combined) approach(reach);
  return stages_.execute(motion, action, combined);
}

// ---- Grip and joint moves (execution/arm_motions.h) ---------------------------------------------------
void PivotExecutor::grip() {
  motions_.grip();
  fingers_closed_ = true;
}

void PivotExecutor::resetToStart() {
  grip();
  motions_.moveTo(settings_.start_pose, resetVelocities(), settings_.reset_max_acceleration, "the start pose");
}

void PivotExecutor::moveToJoints(const Eigen::VectorXd& joints, bool regrip) {
  // Closed on the tool after the last observation already (regrip false): waiting for the fingers
  // again is idle time.
  if (regrip || !fingers_closed_) grip();
  motions_.moveTo(joints, reachVelocities(), settings_.reach_max_acceleration, "the target pose", poseFeedback());
}

ArmMotions::OnCycle PivotExecutor::poseFeedback() {
  // With a target pose, the feedback gets the gripper's distance from it every 0.1 s of a move.
  auto next = std::make_shared<double>(0.0);
  return [this, next](const JointReading& joints, double t) {
    if (!target_ || t < *next) return;
    feedback_.pose_distance = baxter_pivoting::poseError(kinematics_.forward(joints.position), *target_).position;
    publishFeedback();
    *next = t + 0.1;
  };
}

void PivotExecutor::stopArm() {
  // Zero velocities first (takes effect at once in velocity mode), then hold where the arm is.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(kinematics_.jointNames().size()));
  ros::Rate rate(settings_.command_rate);
  const int cycles = std::max(2, static_cast<int>(settings_.stop_hold_time * settings_.command_rate));
  for (int i = 0; i < cycles; ++i) {
    arm_.commandVelocities(zero);
    rate.sleep();
  }
  const BaxterArm::JointSnapshot now = arm_.joints();
  if (!now.stamp.isZero()) arm_.commandPositions(now.position);
}

// ---- The ArmPort (arm_port.h) on Baxter's topics -----------------------------------------------------
double PivotExecutor::clock() { return ros::Time::now().toSec(); }

void PivotExecutor::sleepUntil(double time) { ros::Time::sleepUntil(ros::Time(std::max(0.0, time))); }

void PivotExecutor::check() {
  session_.throwIfCancelled();
  std::string why;
  if (!arm_.enabled(&why)) throw SessionAborted{why};
  const double age = arm_.jointStateAge();
  if (age > settings_.timeouts.joint_states)
    throw SessionAborted{"joint states stopped arriving on /robot/joint_states (none for " + formatShort(age, 3) + " s)"};
}

JointReading PivotExecutor::joints() {
  const double age = arm_.jointStateAge();
  if (age > settings_.timeouts.joint_states)
    throw SessionAborted{"joint states stopped arriving on /robot/joint_states (none for " + formatShort(age, 3) + " s)"};
  const BaxterArm::JointSnapshot now = arm_.joints();
  return {now.position, now.velocity, now.stamp.toSec()};
}

void PivotExecutor::commandVelocities(const Eigen::VectorXd& qdot) { arm_.commandVelocities(qdot); }
void PivotExecutor::commandPositions(const Eigen::VectorXd& q) { arm_.commandPositions(q); }
void PivotExecutor::setPositionSpeedRatio(double ratio) { arm_.setPositionSpeedRatio(ratio); }

void PivotExecutor::gripperGo(double percent) {
  arm_.gripperGo(percent);
  fingers_closed_ = false;  // grip() sets it once the fingers had the time to close
}

double PivotExecutor::fingerDistance() {
  const double percent = arm_.gripperPercent();
  return settings_.gripper_mapping.distanceFromPercent(std::isfinite(percent) ? percent : settings_.grip_percent);
}

double PivotExecutor::cruiseAngle(double from, double fingers_from, double stop_at) {
  std::lock_guard<std::mutex> lock(angles_mutex_);
  return baxter_pivoting::cruiseAngle(std::vector<AngleSample>(angles_.begin(), angles_.end()), from, fingers_from,
                                      stop_at);
}

void PivotExecutor::enterStage(PivotStage stage) { session_.enterStage(stage); }
void PivotExecutor::note(LogLevel level, const std::string& line) { log(level, line); }

}  // namespace baxter_pivoting
