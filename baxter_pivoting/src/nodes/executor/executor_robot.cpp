// The executor node's robot side: what drives Baxter for the session's ports (executor_ros.cpp has
// the ROS side, executor_reach.cpp the reach). The start-up checks (the robot, the gripper's
// calibration); stages 1-3 (stage 1's joint-velocity loop, the stop with the release, the re-grip
// at the predicted stop); the smooth joint moves and holds. Every wait checks for a cancel and for
// faults each command cycle (checkCancelAndFaults).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/execution/stage1_timing.h"
#include "baxter_pivoting/util/format.h"
#include "executor_ros.h"

namespace baxter_pivoting {

namespace {
// s the robot keeps moving on a velocity command with no newer one: Baxter's default
// joint_command_timeout, which the executor leaves as it is.
constexpr double kCommandTimeout = 0.2;
}  // namespace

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
    checkCancelAndFaults();
    const ros::WallTime now = ros::WallTime::now();
    const bool echoed = sent > 0 && arm_.gripperHandled(EndEffectorCommand::CMD_CALIBRATE, sequence);
    const bool error = arm_.gripperError();
    if (now > until) {
      throw SessionAborted{"the gripper did not report calibrated and ready within " + fmt(settings_.timeouts.gripper) +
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

// ---- Stages 1-3 -------------------------------------------------------------------------------------
ExecutedPivot PivotExecutor::executePivot(double angle, const PlanAnswer& action, const Eigen::Isometry3d* target) {
  ReachPlan reach;
  if (target) reach = planCombinedReach(angle, action, *target);
  const ReachPlan* combined = target ? &reach : nullptr;
  const PivotMotion motion = preparePivot(angle, action, combined);
  if (combined) approach(reach);
  const Stage1Outcome accelerated = stage1Accelerate(motion, combined);
  const Stage2Outcome stopped = stage2Release(motion, accelerated.released);
  stage3Rotate(action, stopped, motion.arm_stop_duration);
  ExecutedPivot out;
  if (combined) out.reach_target = reach.target;
  const DeliveredVelocity delivered =
      deliveredInitialVelocity(accelerated.measured(), action.initial_velocity, accelerated.twist_scale);
  out.initial_velocity = delivered.value;
  // The stop as the planner predicted it (the envelope's deceleration and split at this angle).
  const StopProfile expected = stopFor(envelope_, settings_.stop_from_envelope,
                                       StopProfile::finite(settings_.stop_deceleration), angle, action.initial_velocity);
  out.stop = expected;
  if (delivered.measured) {
    ROS_INFO("executor: theta_dot_0 delivered %.3f rad/s (commanded %.3f)", delivered.value, delivered.commanded);
    // The stop's push depends on how theta_dot_0 was made (dynamics/release_model.h StopProfile):
    // the gripper's turn and the pivot point's motion along the tool, measured here with it.
    const PivotMotionShares& s = *accelerated.shares;  // measured: the shares exist
    if (delivered.value != 0.0) {
      const double turn = s.turn / delivered.value, along = s.along / delivered.value;
      ROS_INFO("executor: of theta_dot_0, %.2f across the tool and %.2f from the gripper's turn; the pivot point "
               "also moved along the tool at %.2f of it (the plan's split: turn %.2f, along %.2f)",
               s.across / delivered.value, turn, along, expected.turn_share, expected.along_share);
      if (settings_.stop_split && std::abs(turn) <= kMaxStopShare && std::abs(along) <= kMaxStopShare) {
        out.stop.turn_share = turn;
        out.stop.along_share = along;
      }
    }
  } else {
    ROS_WARN("executor: no usable joint velocities from the cruise (%.3f rad/s); the observation uses the commanded "
             "%.3f rad/s", accelerated.measured(), delivered.commanded);
  }
  // Stage 1's ramp as driven, in the closed grip (with the cruise angle the camera saw, in
  // the session's log): what the estimator needs to tell a slip in the closed grip from friction.
  if (motion.profile.ramp_time > 0.0)
    out.stop = out.stop.withRamp(std::abs(delivered.value) / motion.profile.ramp_time,
                                 settings_.gripper_mapping.distanceFromPercent(settings_.grip_percent));
  // The stop as the joints did it (the release model the estimator fits with).
  const double measured = measuredStopDeceleration(stopped.samples, delivered.value);
  const double resolution = stopResolution(stopped.samples);
  out.stop.deceleration = reportedStopDeceleration(measured, expected.deceleration, delivered.value, resolution);
  ROS_INFO("executor: stop deceleration %.0f rad/s^2 (measured %.0f from %zu joint states %.1f ms apart, expected %.0f)",
           out.stop.deceleration, measured, stopped.samples.size(), resolution * 1e3, expected.deceleration);
  // Where the camera on the gripper saw the tool before the fingers opened: stage 1's slip.
  out.stop.release_angle = cruiseAngleOf(accelerated.cruise);
  return out;
}

PivotExecutor::PivotMotion PivotExecutor::preparePivot(double angle, const PlanAnswer& action,
                                                      const ReachPlan* reach) {
  PivotMotion m;
  m.angle = angle;
  m.initial_velocity = action.initial_velocity;
  // The tool gripped, the pivot point driven along r_perp (and/or the gripper turned about the
  // pivot axis) until an instantaneous stop would leave the tool at theta_dot_0 (Eq. 7).
  m.velocity = stage1Velocity(action.initial_velocity, angle, settings_.coupling_length, settings_.rotation_fraction);
  m.profile = makeStage1Profile(m.velocity, settings_.max_linear_acceleration, settings_.max_angular_acceleration,
                                settings_.cruise_time);
  // Relative to the stop command; negative: before it (the fingers open while the arm cruises).
  m.release_at = releaseAt(action.finger_distance);
  m.profile.cruise_time = stage1CruiseTime(m.release_at);
  m.tip_T_pivot = lookup(settings_.tip_link, settings_.pivot_frame);
  m.release_percent = settings_.gripper_mapping.percentFromDistance(action.finger_distance);
  m.arm_stop_duration = settings_.arm_stop_duration;
  if (reach) {
    // The reach's final segment as planned from its via point (the arm is not there yet): the same
    // law, the same cruise (the fingers' timing), checked by planReach.
    m.envelope_law = true;
    m.profile = reach->final_segment;
    m.arm_stop_duration = reach->stop_time;
    stage1_setup_.tip_T_pivot = m.tip_T_pivot;
    return m;
  }
  if (!envelope_.empty()) {
    prepareEnvelopeStage1(m);
    return m;
  }
  const double travel = m.profile.distance(m.velocity.linearSpeed());
  if (travel > settings_.max_stage1_distance)
    throw SessionAborted{"stage 1 needs " + fmt(travel) + " m of travel at " + fmt(m.velocity.linearSpeed()) +
                  " m/s but the start pose leaves " + fmt(settings_.max_stage1_distance) +
                  " m (executor stage1/max_distance binds)"};
  return m;
}

void PivotExecutor::prepareEnvelopeStage1(PivotMotion& m) {
  const double initial_velocity = m.initial_velocity;
  // The motion the planner's envelope was computed for, from where the arm is now, with the
  // cruise the fingers need: the check gives the ramp and the stop time, or names what binds.
  Stage1Setup setup = stage1_setup_;
  setup.start_pose = currentJoints();
  setup.tip_T_pivot = m.tip_T_pivot;
  setup.stage1.cruise_time = m.profile.cruise_time;
  Stage1Check c;
  try {
    c = checkStage1(kinematics_, setup, m.angle, initial_velocity);
  } catch (const std::invalid_argument& e) {
    throw SessionAborted{std::string("stage 1 cannot be checked: ") + e.what()};
  }
  if (!c.feasible)
    throw SessionAborted{"theta_dot_0 = " + fmt(initial_velocity) + " rad/s at " + fmt(m.angle) +
                  " rad is not deliverable from the current pose: " + describe(c, kinematics_)};
  m.envelope_law = true;
  m.profile.ramp_time = c.ramp_time;
  m.arm_stop_duration = c.stop_time;
  stage1_setup_.tip_T_pivot = m.tip_T_pivot;
}

PivotExecutor::Stage1Outcome PivotExecutor::stage1Accelerate(const PivotMotion& m, const ReachPlan* reach) {
  // Stage 1: ramp up to the planned velocity and cruise; the fingers start opening during the
  // cruise when they need longer than the stop to reach d*.
  setStage(PivotStage::kAccelerating);
  ros::Rate rate(settings_.command_rate);
  const ros::Time start = ros::Time::now();
  Stage1Outcome out;
  // The profile's own clock, for a loop that runs late (stage1_timing.h): a late cycle would
  // otherwise command the ramp's accumulated step at once, which the joints take at their
  // acceleration limits (the closed grip slipped -0.015 rad during one 15 rad/s ramp), and a
  // stretched ramp carries the arm farther than planned (a stalled loop aborted at the joint limits).
  // Blended into a reach: the approach still runs for blend_time, its velocity added to stage 1's;
  // there the clock only stretches (the approach's own deceleration is in the same command).
  const double blend = reach ? reach->blend_time : 0.0;
  const double allowance = std::max(1.5 / settings_.command_rate, settings_.late_step);
  Stage1Timing timing(m.profile, m.release_at, allowance, kCommandTimeout, blend);
  const std::optional<JointMove> carried = blend > 0.0 ? std::optional<JointMove>(reachApproach(*reach)) : std::nullopt;
  const double carried_from = carried ? carried->duration() - blend : 0.0;
  while (true) {
    checkCancelAndFaults();
    const Stage1Timing::Cycle cycle = timing.advance((ros::Time::now() - start).toSec());
    if (cycle.release) {
      arm_.gripperGo(m.release_percent);
      fingers_closed_ = false;
      out.released = true;
      out.cruise.fingers_from = ros::Time::now() + ros::Duration(settings_.gripper_timing.latency);
    }
    if (cycle.stop) {
      out.cruise.stop_at = ros::Time::now();
      if (!out.released || out.cruise.fingers_from > out.cruise.stop_at) out.cruise.fingers_from = out.cruise.stop_at;
      break;
    }
    const double t = timing.clock();
    const Eigen::VectorXd q = currentJoints();
    double scale = 1.0;
    Eigen::VectorXd qdot;
    if (m.envelope_law) {
      Stage1Setup setup = stage1_setup_;
      setup.tip_T_pivot = m.tip_T_pivot;
      qdot = stage1JointVelocities(kinematics_, q, setup, m.angle, m.initial_velocity, cycle.scale, &scale);
    } else {
      const Twist twist = tipTwistForPivotVelocity(kinematics_.forward(q), m.tip_T_pivot, m.velocity, cycle.scale);
      qdot = kinematics_.twistToJointVelocities(q, twist, settings_.kinematics_damping, settings_.kinematics_horizon,
                                                &scale);
    }
    if (t >= m.profile.ramp_time) out.twist_scale = std::min(out.twist_scale, scale);
    if (cycle.scale > 0.0 && scale < settings_.min_twist_scale)
      throw SessionAborted{"the joint limits bind in stage 1: only " + fmt(100.0 * scale, 3) + " % of theta_dot_0 = " +
                    fmt(m.initial_velocity) + " rad/s (" + fmt(m.velocity.linearSpeed()) +
                    " m/s) is deliverable from the start pose (lower the planner's velocity limit or choose a start "
                    "pose with more room)"};
    if (carried && t < blend) {
      const std::vector<double> v = carried->velocityAt(carried_from + t);
      qdot += Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
    }
    arm_.commandVelocities(qdot);
    rate.sleep();
  }
  if (timing.lateCycles() > 0)
    ROS_INFO("executor: stage 1 ran late: %d command cycles more than %.1f ms apart (the longest %.1f ms); travel "
             "%.4f s at full speed, planned %.4f", timing.lateCycles(), 1e3 * allowance, 1e3 * timing.largestGap(),
             timing.travel(), timing.plannedTravel());
  // What the stop hands the tool, from the joints' own velocities at full speed.
  const double cruise_start = timing.cruiseStart();
  if (!std::isnan(cruise_start)) {
    out.cruise.from = start + ros::Duration(cruise_start);
    out.shares = measuredCruiseShares(m.angle, m.tip_T_pivot, out.cruise.from);
  }
  return out;
}

PivotExecutor::Stage2Outcome PivotExecutor::stage2Release(const PivotMotion& m, bool released) {
  // Stage 2: stop as abruptly as the arm allows; the fingers reach d* at the sync point.
  setStage(PivotStage::kReleasing);
  ros::Rate rate(settings_.command_rate);
  Stage2Outcome out;
  out.stop = ros::Time::now();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(kinematics_.jointNames().size()));
  const double zero_until = std::max(settings_.stop_hold_time, m.release_at);
  ros::Time last_stamp;
  while (true) {
    checkCancelAndFaults();
    const double t = (ros::Time::now() - out.stop).toSec();
    const BaxterArm::JointSnapshot joints = arm_.joints();
    if (joints.stamp > last_stamp && joints.velocity.allFinite()) {
      last_stamp = joints.stamp;
      out.samples.push_back({(joints.stamp - out.stop).toSec(), equivalentVelocity(joints, m.angle, m.tip_T_pivot)});
    }
    if (!released && t >= m.release_at) {
      arm_.gripperGo(m.release_percent);
      fingers_closed_ = false;
      released = true;
    }
    if (t >= zero_until) break;
    arm_.commandVelocities(zero);
    rate.sleep();
  }
  out.hold = currentJoints();
  arm_.commandPositions(out.hold);
  return out;
}

void PivotExecutor::stage3Rotate(const PlanAnswer& action, const Stage2Outcome& stopped,
                                 double arm_stop_duration) {
  // Stage 3: the tool turns freely. Where gravity would pull it back once it stops, close the
  // fingers at the predicted stop time (paper Sec. IV-A.3).
  setStage(PivotStage::kRotating);
  const double grip_distance = settings_.gripper_mapping.distanceFromPercent(settings_.grip_percent);
  const double stop_time = std::max(0.0, action.predicted_stop_time);
  if (!action.held_at_stop) {
    const double regrip_at = regripCommandTime(settings_.gripper_timing, action.finger_distance, grip_distance,
                                               arm_stop_duration, stop_time);
    const double wait = regrip_at - (ros::Time::now() - stopped.stop).toSec();
    if (wait > 0.0) holdFor(stopped.hold, wait);
    arm_.gripperGo(settings_.grip_percent);
  }
  const double settle = arm_stop_duration + stop_time + settings_.timeouts.settle -
                        (ros::Time::now() - stopped.stop).toSec();
  if (settle > 0.0) holdFor(stopped.hold, settle);
}

double PivotExecutor::cruiseAngleOf(const CruiseWindow& w) {
  if (w.from.isZero() || w.fingers_from < w.from) return std::numeric_limits<double>::quiet_NaN();
  std::lock_guard<std::mutex> lock(angles_mutex_);
  return cruiseAngle(std::vector<AngleSample>(angles_.begin(), angles_.end()), w.from.toSec(), w.fingers_from.toSec(),
                     w.stop_at.toSec());
}

std::optional<PivotMotionShares> PivotExecutor::measuredCruiseShares(double angle, const Eigen::Isometry3d& tip_T_pivot,
                                                                     const ros::Time& cruise_start) const {
  const BaxterArm::JointSnapshot joints = arm_.joints();
  if (joints.stamp < cruise_start || !joints.velocity.allFinite()) return std::nullopt;
  return motionShares(joints, angle, tip_T_pivot);
}

double PivotExecutor::equivalentVelocity(const BaxterArm::JointSnapshot& joints, double angle,
                                         const Eigen::Isometry3d& tip_T_pivot) const {
  const PivotMotionShares s = motionShares(joints, angle, tip_T_pivot);
  return s.across + s.turn;
}

PivotMotionShares PivotExecutor::motionShares(const BaxterArm::JointSnapshot& joints, double angle,
                                              const Eigen::Isometry3d& tip_T_pivot) const {
  const Twist pivot_twist = kinematics_.jacobianAt(joints.position, tip_T_pivot) * joints.velocity;
  const Eigen::Matrix3d base_R_pivot = (kinematics_.forward(joints.position) * tip_T_pivot).linear();
  return pivotMotionShares(base_R_pivot, pivot_twist, angle, settings_.coupling_length);
}

// ---- Grip and joint moves -----------------------------------------------------------------------------
void PivotExecutor::grip() {
  const double from = fingerDistanceNow();
  const double to = settings_.gripper_mapping.distanceFromPercent(settings_.grip_percent);
  arm_.gripperGo(settings_.grip_percent);
  const Eigen::VectorXd hold = currentJoints();
  // The fingers stop on the tool (not at the commanded percent), so wait the travel time.
  holdFor(hold, settings_.gripper_timing.travelTime(from, to) + 0.05);
  fingers_closed_ = true;
}

void PivotExecutor::resetToStart() {
  grip();
  moveJoints(settings_.start_pose, resetVelocities(), settings_.reset_max_acceleration, "the start pose", false);
}

void PivotExecutor::moveToJoints(const Eigen::VectorXd& joints, bool regrip) {
  // Closed on the tool after the last observation already (regrip false): waiting for the fingers
  // again is idle time.
  if (regrip || !fingers_closed_) grip();
  moveJoints(joints, reachVelocities(), settings_.reach_max_acceleration, "the target pose", true);
}

void PivotExecutor::moveJoints(const Eigen::VectorXd& to, const std::vector<double>& max_velocities,
                               double max_acceleration, const std::string& what, bool pose_feedback) {
  arm_.setPositionSpeedRatio(settings_.position_speed_ratio);
  const Eigen::VectorXd q0 = currentJoints();
  const JointMove move(std::vector<double>(q0.data(), q0.data() + q0.size()),
                       std::vector<double>(to.data(), to.data() + to.size()), max_velocities, max_acceleration);
  if (move.duration() > settings_.timeouts.reset)
    throw SessionAborted{"the move to " + what + " would take " + fmt(move.duration()) + " s, more than timeouts/reset"};
  followMove(move, move.duration(), to, settings_.moves_in_velocity_mode, what, pose_feedback);
  arm_.commandPositions(to);
}

// ---- Pivoting while reaching --------------------------------------------------------------------------
double PivotExecutor::releaseAt(double finger_distance) const {
  return releaseCommandTime(settings_.gripper_timing, fingerDistanceNow(), finger_distance,
                            settings_.release_sync_offset);
}

double PivotExecutor::stage1CruiseTime(double release_at) const {
  // The fingers must not loosen while the arm still accelerates, or the tool would lag behind:
  // they start to move a latency after the release command, so the command may go out that much
  // before the cruise begins (one command period to spare). Counting the latency too stretched
  // the cruise to 0.08 s at 17.1 mm, past what the envelope tabulates (stage1/cruise_time), and
  // downward plans at the table's edge then travelled 0.401-0.406 m against max_distance 0.4.
  return std::max(settings_.cruise_time,
                  -release_at - settings_.gripper_timing.latency + 1.0 / settings_.command_rate);
}

// ---- Holds and stops -------------------------------------------------------------------------------
void PivotExecutor::holdFor(const Eigen::VectorXd& hold, double seconds) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(std::max(0.0, seconds));
  ros::Rate rate(settings_.command_rate);
  int cycle = 0;
  while (ros::WallTime::now() < until) {
    checkCancelAndFaults();
    // Position mode never times out on Baxter; resending at 20 Hz keeps a late subscriber informed.
    if (cycle++ % std::max(1, static_cast<int>(settings_.command_rate / 20.0)) == 0) arm_.commandPositions(hold);
    rate.sleep();
  }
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

}  // namespace baxter_pivoting
