// Algorithm 1 on the robot. Every wait is a loop of command cycles that checks for a cancel and
// for faults, so a goal ends (preempted or aborted, arm stopped, tool gripped) within a bounded time
// whatever fails.
#include "executor_ros.h"

#include <tf2_eigen/tf2_eigen.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

#include "async_service_call.h"
#include "baxter_pivoting/AddObservation.h"
#include "baxter_pivoting/MeasureAngle.h"
#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/execution/stage1_timing.h"
#include "baxter_pivoting/planner/pivot_planner.h"
#include "baxter_pivoting/ros/envelope_params.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {
const char* stageName(uint8_t stage) {
  switch (stage) {
    case PivotFeedback::STAGE_MEASURING: return "measuring";
    case PivotFeedback::STAGE_PLANNING: return "planning";
    case PivotFeedback::STAGE_ACCELERATING: return "stage 1 accelerating";
    case PivotFeedback::STAGE_RELEASING: return "stage 2 releasing";
    case PivotFeedback::STAGE_ROTATING: return "stage 3 rotating";
    case PivotFeedback::STAGE_OBSERVING: return "observing";
    case PivotFeedback::STAGE_ESTIMATING: return "estimating";
    case PivotFeedback::STAGE_RESETTING: return "resetting";
    case PivotFeedback::STAGE_REACHING: return "reaching";
  }
  return "unknown";
}
// Longest quote of another node's message in a result.
constexpr size_t kEchoedMessage = 300;
// s the robot keeps moving on a velocity command with no newer one: Baxter's default
// joint_command_timeout, which the executor leaves as it is.
constexpr double kCommandTimeout = 0.2;
std::string fmt(double x, int precision = 4) {
  std::ostringstream os;
  os << std::setprecision(precision) << x;
  return os.str();
}
}  // namespace

PivotExecutor::PivotExecutor(ros::NodeHandle& nh, const ExecutorSettings& settings, ArmKinematics kinematics)
    : nh_(nh),
      settings_(settings),
      kinematics_(std::move(kinematics)),
      arm_(nh_, settings.side, kinematics_.jointNames()),
      tf_listener_(tf_buffer_),
      server_(nh_, "pivot", false) {
  // The same table the planner plans within (ros/envelope_params.h), for the configured start pose.
  const std::vector<double> start(settings_.start_pose.data(), settings_.start_pose.data() + settings_.start_pose.size());
  envelope_ = loadVelocityEnvelope(nh_, start);
  if (!envelope_.empty()) {
    stage1_setup_ = loadStage1Setup(nh_, start);
    ROS_INFO("executor: velocity envelope over %zu tool angles (at least %.2f rad/s towards larger, %.2f towards "
             "smaller angles)", envelope_.angles().size(), envelope_.minimum(1.0), envelope_.minimum(-1.0));
  }
  measure_client_ = nh_.serviceClient<MeasureAngle>("measure_angle");
  plan_client_ = nh_.serviceClient<PlanPivot>("plan");
  observation_client_ = nh_.serviceClient<AddObservation>("add_observation");
  friction_sub_ = nh_.subscribe("friction", 1, &PivotExecutor::onFriction, this);
  angle_sub_ = nh_.subscribe("tool_angle", 50, &PivotExecutor::onToolAngle, this);
  server_.registerGoalCallback([this](GoalHandle gh) { onGoal(gh); });
  server_.registerCancelCallback([this](GoalHandle gh) { onCancel(gh); });
  server_.start();
  ROS_INFO("executor: action server %s ready (side %s)", nh_.resolveName("pivot").c_str(), settings_.side.c_str());
}

PivotExecutor::~PivotExecutor() {
  cancel_requested_ = true;
  if (worker_.joinable()) worker_.join();
}

// ---- Action callbacks (spinner threads) --------------------------------------------------------
void PivotExecutor::onGoal(GoalHandle gh) {
  std::lock_guard<std::mutex> lock(goal_mutex_);
  PivotResult rejected;
  if (busy_) {
    rejected.message = "rejected: a goal is already active (" + active_status_ + "); cancel it first";
    ROS_WARN("executor: %s", rejected.message.c_str());
    gh.setRejected(rejected, rejected.message);
    return;
  }
  const auto& g = *gh.getGoal();
  PivotGoalRequest request{g.target_angle, g.tolerance, g.max_attempts, g.side};
  const ResolvedGoal goal =
      resolveGoal(request, settings_.limits, settings_.default_tolerance, settings_.default_max_attempts);
  std::string pose_problem;
  if (goal.valid && !g.target_pose.header.frame_id.empty()) {
    const auto& p = g.target_pose.pose;
    pose_problem = targetPoseProblem(g.target_pose.header.frame_id, Eigen::Vector3d(p.position.x, p.position.y, p.position.z),
                                     Eigen::Vector4d(p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w),
                                     g.reach_mode);
  }
  if (!goal.valid || !pose_problem.empty()) {
    rejected.message = "rejected: " + (goal.valid ? pose_problem : goal.reason);
    ROS_WARN("executor: %s", rejected.message.c_str());
    gh.setRejected(rejected, rejected.message);
    return;
  }
  if (worker_.joinable()) worker_.join();  // the previous goal's thread has already sent its result
  busy_ = true;
  cancel_requested_ = false;
  active_ = gh;
  active_status_ = "attempt 1, start-up checks";
  active_stage_ = "start-up checks";
  cancelled_during_.clear();
  gh.setAccepted("accepted");
  worker_ = std::thread(&PivotExecutor::runGoal, this, gh, goal, g);
}

void PivotExecutor::onCancel(GoalHandle gh) {
  std::lock_guard<std::mutex> lock(goal_mutex_);
  if (!busy_ || !(gh == active_)) return;
  // The goal thread stops the arm at its next check, which may fall in the next stage: the
  // result names the stage the cancel arrived in.
  if (!cancel_requested_) cancelled_during_ = active_stage_;
  cancel_requested_ = true;
}

void PivotExecutor::onFriction(const FrictionEstimate::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(friction_mutex_);
  mu_ = msg->mu;
  xi_ = msg->xi;
  identified_ = msg->identified;
  estimate_distances_.estimateChanged(msg->observations_used);
}

// ---- One goal (its own thread): Algorithm 1 ------------------------------------------------------
void PivotExecutor::runGoal(GoalHandle gh, ResolvedGoal goal, PivotGoal msg) {
  std::ostringstream label;
  label << "g" << std::fixed << std::setprecision(3) << ros::WallTime::now().toSec();
  GoalRun run(goal, label.str());
  feedback_ = PivotFeedback();
  feedback_.stage_name = "start-up checks";
  stage_log_ = {{feedback_.stage_name, ros::WallTime::now()}};
  fingers_closed_ = false;  // unknown until this goal grips
  const double nan = std::numeric_limits<double>::quiet_NaN();
  feedback_.pose_distance = nan;
  run.result.pose_position_error = run.result.pose_orientation_error = nan;
  run.reach = !msg.target_pose.header.frame_id.empty();
  run.may_fall_back = msg.reach_mode == PivotGoal::REACH_MAY_FALL_BACK;
  {
    std::lock_guard<std::mutex> lock(friction_mutex_);
    feedback_.mu = mu_;
    feedback_.xi = xi_;
  }
  ROS_INFO("executor: goal %.4f rad (tolerance %.4f, up to %u attempts)", goal.target_angle, goal.tolerance,
           goal.max_attempts);
  End end = End::kAborted;
  std::string message;
  try {
    waitForRobot();
    feedback_.attempt = 1;
    if (run.reach) {
      // Combined: each attempt's reach starts where the arm is (the first from wherever the
      // client left it, later ones from the target pose), so there is no return to the start pose.
      run.base_T_target = targetInBase(msg.target_pose);
      run.combined = true;
      ROS_INFO("executor: target pose (%.3f, %.3f, %.3f) m in %s", run.base_T_target.translation().x(),
               run.base_T_target.translation().y(), run.base_T_target.translation().z(), settings_.base_frame.c_str());
    }
    if (!run.combined) returnToStart();
    bool reached = false;
    for (unsigned attempt = 1; attempt <= goal.max_attempts && !reached; ++attempt) {
      reached = runAttempt(attempt, run);
      if (!reached && attempt < goal.max_attempts) prepareNextAttempt(run);
    }
    if (reached && run.reach) finishReach(run);
    const std::string attempts = formatNumber(run.log.entries().size()) + " attempt(s)";
    if (reached) {
      end = End::kSucceeded;
      message = "reached " + fmt(run.angle) + " rad (target " + fmt(goal.target_angle) + " +- " + fmt(goal.tolerance) +
                ") in " + attempts;
    } else {
      message = "not within " + fmt(goal.tolerance) + " rad of " + fmt(goal.target_angle) + " after " + attempts +
                "; final angle " + fmt(run.angle) + " rad";
    }
  } catch (const Preempted&) {
    end = End::kPreempted;
    std::string stage;
    {
      std::lock_guard<std::mutex> lock(goal_mutex_);
      stage = cancelled_during_.empty() ? feedback_.stage_name : cancelled_during_;
    }
    message = "cancelled during " + stage + "; arm stopped, tool gripped";
  } catch (const Aborted& a) {
    message = "aborted during " + feedback_.stage_name + ": " + a.message;
  } catch (const std::exception& e) {
    message = "aborted during " + feedback_.stage_name + ": " + e.what();
  }
  finishGoal(gh, end, message, run);
}

void PivotExecutor::waitForRobot() {
  // The robot must be enabled and reporting before anything moves.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(settings_.timeouts.robot_state);
  std::string why;
  // A goal right after start-up may come before the gripper's command topic is connected (a
  // command sent then would be lost) or before its first state (calibration and the echo of a
  // command are read from it).
  while (!arm_.enabled(&why) || arm_.jointStateAge() > settings_.timeouts.joint_states || !arm_.gripperKnown() ||
         !arm_.gripperStateKnown() || !arm_.gripperCommandConnected()) {
    if (cancel_requested_) throw Preempted{};
    if (ros::WallTime::now() > deadline) {
      if (!arm_.enabled(&why)) throw Aborted{why};
      const std::string gripper = "/robot/end_effector/" + settings_.side + "_gripper";
      if (!arm_.gripperKnown()) throw Aborted{"no state or properties from " + gripper};
      if (!arm_.gripperStateKnown()) throw Aborted{"no state from " + gripper + "/state"};
      if (!arm_.gripperCommandConnected()) throw Aborted{"nothing subscribes to " + gripper + "/command"};
      throw Aborted{"no joint states on /robot/joint_states for the " + settings_.side + " arm"};
    }
    ros::WallDuration(0.01).sleep();
  }
  calibrateGripper();
  // The release timing assumes the configured finger speed (baxter_interface's default is 50 %).
  arm_.gripperConfigureVelocity(settings_.gripper_velocity);
  waitForHelpers();
}

void PivotExecutor::waitForHelpers() {
  // A goal right after start-up may come before the planner (which computes the velocity envelope
  // first), the tag node or the estimator offer their services, or while a respawned one restarts:
  // wait for each within its call timeout. One that disappears later, mid-goal, still aborts the
  // goal at once naming it (callService).
  const std::pair<ros::ServiceClient*, double> helpers[] = {{&measure_client_, settings_.timeouts.measure},
                                                           {&plan_client_, settings_.timeouts.plan},
                                                           {&observation_client_, settings_.timeouts.estimate}};
  for (const auto& h : helpers) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(h.second);
    while (!h.first->exists()) {
      checkCancelAndFaults();
      if (ros::WallTime::now() > until)
        throw Aborted{h.first->getService() + " is not available after " + fmt(h.second) + " s"};
      ros::WallDuration(0.05).sleep();
    }
  }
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
      throw Aborted{"the gripper did not report calibrated and ready within " + fmt(settings_.timeouts.gripper) +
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

bool PivotExecutor::runAttempt(unsigned attempt, GoalRun& run) {
  const ResolvedGoal& goal = run.goal;
  feedback_.attempt = attempt;
  // Measure theta (the tool still); done when it is there already.
  setStage(PivotFeedback::STAGE_MEASURING);
  const double start = measureAngle();
  run.angle = start;
  feedback_.current_angle = start;
  publishFeedback();
  if (GoalRegion{goal.target_angle, goal.tolerance}.contains(start)) return true;
  // Plan (theta_dot_0*, d*) under the latest estimate, for the plane of rotation where stage 1
  // ends: the target pose's when combined (its pivot plane may be tilted), else the start pose's.
  const InPlaneGravity gravity =
      run.combined ? gravityAt(run.base_T_target * lookup(settings_.tip_link, settings_.pivot_frame))
                   : gravityInPivotFrame();
  setStage(PivotFeedback::STAGE_PLANNING);
  // Checked against the envelope only where it was computed: at the start pose. Combined, stage 1 is
  // checked into the target pose; reaching then pivoting, from it (prepareEnvelopeStage1).
  const bool at_start_pose = !run.combined && run.fallback != ReachFallback::kReachThenPivot;
  std::vector<double> tried;
  {
    std::lock_guard<std::mutex> lock(friction_mutex_);
    tried = estimate_distances_.together(run.tried);
  }
  // The attempts left bound the plan: a longer one that keeps the tool only where it fits.
  const unsigned attempts_left = goal.max_attempts >= attempt ? goal.max_attempts - attempt + 1 : 1;
  const PlanPivot::Response action = plan(start, goal, gravity, tried, at_start_pose, attempts_left);
  run.tried.push_back(action.finger_distance);
  feedback_.initial_velocity = action.initial_velocity;
  feedback_.finger_distance = action.finger_distance;
  // Stages 1-3. The observation carries the velocity the arm delivered (the limits may have scaled it).
  PlanPivot::Response executed = action;
  ExecutedPivot pivot;
  try {
    pivot = executePivot(start, action, run);
  } catch (const CombineInfeasible& c) {
    // Nothing has moved yet: when the goal allows it, reach then pivot or pivot then reach; this
    // attempt starts over where the pivot happens (its plane's gravity, a new measurement).
    run.result.reach_limit = c.reason;
    run.combined = false;
    if (!run.may_fall_back) throw Aborted{"cannot pivot while reaching the target pose: " + c.reason};
    run.tried.pop_back();
    fallBack(start, action, c.reason, run);
    return runAttempt(attempt, run);
  }
  executed.initial_velocity = pivot.initial_velocity;
  // The pivot is executed: it counts, and is recorded, whatever happens to its observation (the
  // observed angle stays NaN and the estimate the plan's until they are known).
  AttemptEntry entry;
  entry.attempt = attempt;
  entry.target_angle = goal.target_angle;
  entry.tolerance = goal.tolerance;
  entry.start_angle = start;
  entry.initial_velocity = executed.initial_velocity;
  entry.finger_distance = action.finger_distance;
  entry.gravity = gravity.g_p;
  entry.predicted_angle = action.predicted_angle;
  entry.observed_angle = std::numeric_limits<double>::quiet_NaN();
  entry.mu = action.mu;
  entry.xi = action.xi;
  try {
    // Where the camera on the gripper saw the tool before the fingers opened: stage 1's slip.
    StopProfile stop = pivot.stop;
    stop.release_angle = cruiseAngleOf(pivot);
    if (std::isfinite(stop.release_angle))
      ROS_INFO("executor: in the cruise the tool was at %.4f rad (%+.4f from the start)", stop.release_angle,
               stop.release_angle - start);
    observeAndEstimate(executed, stop, gravity, entry, run);
  } catch (...) {
    recordAttempt(entry, run);
    throw;
  }
  recordAttempt(entry, run);
  ROS_INFO("executor: attempt %u: %.4f -> %.4f rad (predicted %.4f) with %.3f rad/s, d %.5f m; mu %.5g xi %.4g",
           attempt, start, entry.observed_angle, action.predicted_angle, action.initial_velocity,
           action.finger_distance, entry.mu, entry.xi);
  return entry.reached;
}

void PivotExecutor::observeAndEstimate(const PlanPivot::Response& executed, const StopProfile& stop,
                                       const InPlaneGravity& gravity, AttemptEntry& entry, GoalRun& run) {
  // Measure where the tool stopped, then hold it for the estimate and the reset.
  setStage(PivotFeedback::STAGE_OBSERVING);
  const double observed = observeAfterPivot();
  entry.observed_angle = observed;
  entry.reached = GoalRegion{entry.target_angle, entry.tolerance}.contains(observed);
  run.angle = observed;
  feedback_.current_angle = observed;
  grip();
  // Refit mu, xi: the planner uses the new estimate from its next call.
  setStage(PivotFeedback::STAGE_ESTIMATING);
  const FrictionEstimate estimate = addObservation(entry.start_angle, executed, stop, gravity, observed);
  entry.mu = feedback_.mu = estimate.mu;
  entry.xi = feedback_.xi = estimate.xi;
  {
    std::lock_guard<std::mutex> lock(friction_mutex_);
    identified_ = estimate.identified;
    estimate_distances_.accepted(executed.finger_distance, estimate.observations_used);
  }
  publishFeedback();
}

void PivotExecutor::recordAttempt(const AttemptEntry& entry, GoalRun& run) {
  run.log.add(entry);
  run.result.records.push_back(toAttemptRecord<AttemptRecord>(entry));
}

void PivotExecutor::finishGoal(GoalHandle& gh, End end, const std::string& message, GoalRun& run) {
  PivotResult& result = run.result;
  result.attempts = static_cast<uint32_t>(run.log.entries().size());
  result.success = end == End::kSucceeded;
  result.final_angle = run.angle;
  if (end != End::kSucceeded) {
    stopArm();
    try {
      arm_.gripperGo(settings_.grip_percent);
    } catch (...) {
    }
    // After a lost tool the angle is unknown (NaN), not the attempt's start.
    result.final_angle =
        run.log.entries().empty() ? feedback_.current_angle : run.log.entries().back().observed_angle;
  }
  result.message = message;
  if (run.reach && !std::isfinite(result.pose_position_error)) {
    // Where the gripper ended, also when the goal did not succeed (a cancel mid-reach, a miss).
    const BaxterArm::JointSnapshot now = arm_.joints();
    if (!now.stamp.isZero() && now.position.allFinite()) {
      const PoseError e = poseError(kinematics_.forward(now.position), run.base_T_target);
      result.pose_position_error = e.position;
      result.pose_orientation_error = e.orientation;
    }
    result.combined = run.combined;
  }
  if (!settings_.csv_path.empty() && !run.log.entries().empty()) {
    std::string error;
    if (!run.log.appendCsv(settings_.csv_path, &error))
      ROS_WARN("executor: attempt records not written: %s", error.c_str());
  }
  ROS_INFO("executor: %s", message.c_str());
  ROS_INFO("executor: time by stage: %s", stageTimes().c_str());
  {
    std::lock_guard<std::mutex> lock(goal_mutex_);
    busy_ = false;
  }
  switch (end) {
    case End::kSucceeded: gh.setSucceeded(result, message); break;
    case End::kPreempted: gh.setCanceled(result, message); break;
    case End::kAborted: gh.setAborted(result, message); break;
  }
}

// ---- Stages ------------------------------------------------------------------------------------
MeasureAngle::Response PivotExecutor::requestMeasurement() {
  MeasureAngle srv;
  srv.request.timeout = settings_.timeouts.measure;
  // The tag node bounds its own wait; a margin on top covers a node that does not answer at all.
  const MeasureAngle out =
      callService(measure_client_, srv, settings_.timeouts.measure + 2.0, "the tag angle node (measure_angle)");
  if (out.response.success && !std::isfinite(out.response.angle))
    throw Aborted{"measure_angle returned a non-finite angle"};
  return out.response;
}

double PivotExecutor::measureAngle() {
  const MeasureAngle::Response r = requestMeasurement();
  if (!r.success) throw Aborted{"the tool angle could not be measured: " + clipEchoed(r.message, kEchoedMessage)};
  return r.angle;
}

double PivotExecutor::observeAfterPivot() {
  const MeasureAngle::Response r = requestMeasurement();
  if (r.success) return r.angle;
  // The camera works but the tool is not where the fingers hold it: a lost tool, not a camera fault.
  if (failedObservationMeansLostTool(r.message))
    throw Aborted{"tool lost: no tag after the pivot (" + clipEchoed(r.message, kEchoedMessage) + ")"};
  throw Aborted{"the tool angle could not be measured after the pivot: " + clipEchoed(r.message, kEchoedMessage)};
}

InPlaneGravity PivotExecutor::gravityInPivotFrame() {
  return gravityAt(lookup(settings_.base_frame, settings_.pivot_frame));
}

InPlaneGravity PivotExecutor::gravityAt(const Eigen::Isometry3d& base_T_pivot) const {
  const Eigen::Vector3d g = base_T_pivot.linear().transpose() * Eigen::Vector3d(0.0, 0.0, -settings_.gravity);
  return planeGravityFromPivotFrame(g.x(), g.y(), settings_.horizontal_threshold);
}

PlanPivot::Response PivotExecutor::requestPlan(double angle, const ResolvedGoal& goal, const InPlaneGravity& gravity,
                                               const std::vector<double>& explore_away_from,
                                               bool closest_if_unreachable, unsigned attempts_left) {
  PlanPivot srv;
  srv.request.current_angle = planningStartAngle(angle, settings_.limits.min_target, goal.tolerance, goal.target_angle);
  srv.request.target_angle = goal.target_angle;
  srv.request.tolerance = goal.tolerance;
  srv.request.gravity = gravity.g_p;
  srv.request.gravity_direction = gravity.direction;
  srv.request.method = settings_.plan_method;
  srv.request.explore_away_from = explore_away_from;
  srv.request.closest_if_unreachable = closest_if_unreachable;
  srv.request.max_steps = static_cast<int>(attempts_left);
  return callService(plan_client_, srv, settings_.timeouts.plan, "the planner (plan)").response;
}

namespace {
PlannedPivot plannedPivot(const PlanPivot::Response& a) {
  PlannedPivot p;
  return copyPlannedAction(a, p);
}
}  // namespace

PlanPivot::Response PivotExecutor::plan(double angle, const ResolvedGoal& goal, const InPlaneGravity& gravity,
                                        const std::vector<double>& tried, bool at_start_pose,
                                        unsigned attempts_left) {
  bool identified;
  {
    std::lock_guard<std::mutex> lock(friction_mutex_);
    identified = identified_;
  }
  // An estimate not yet identified may be far off (the paper's guess): a target it cannot reach
  // is approached as closely as it allows, and the observation corrects it.
  const bool closest = settings_.closest_if_unreachable && !identified;
  PlanPivot::Response a = requestPlan(angle, goal, gravity, {}, closest, attempts_left);
  if (!a.success) throw Aborted{"the planner found no action: " + clipEchoed(a.message, kEchoedMessage)};
  if (a.steps_to_goal == kUnreachable)
    ROS_WARN("executor: %s (friction not yet identified: pivoting to learn it)", a.message.c_str());
  // Identification: a pivot at another finger distance, when it is as short a plan and nearly as
  // likely to succeed (the order: algorithm1.h). Q-learning has no such choice (the planner
  // refuses explore_away_from); then the plain answer stands.
  if (needsIdentification(settings_.vary_finger_distance, identified)) {
    IdentificationProbe probe(plannedPivot(a), tried, settings_.gripper_mapping.closed_distance,
                              settings_.max_probability_loss, settings_.max_contact_loss);
    while (!probe.finished()) {
      const PlanPivot::Response candidate = requestPlan(angle, goal, gravity, probe.awayFrom(), closest, attempts_left);
      if (probe.offer(plannedPivot(candidate))) {
        ROS_INFO("executor: friction not yet identified: d %.4f m instead of %.4f m (P(contact loss) %.4f instead of "
                 "%.4f; %s)", candidate.finger_distance, a.finger_distance, candidate.contact_loss_probability,
                 a.contact_loss_probability, candidate.message.c_str());
        a = candidate;
      }
    }
  }
  // With the envelope, it alone bounds theta_dot_0 (per angle and direction, tolerantly).
  const double cap = envelope_.empty() ? settings_.max_initial_velocity : std::numeric_limits<double>::infinity();
  std::string problem = plannedPivotProblem(plannedPivot(a), cap, settings_.gripper_mapping);
  if (problem.empty() && at_start_pose) problem = envelopeProblem(envelope_, angle, a.initial_velocity);
  if (!problem.empty()) throw Aborted{problem};
  {
    std::lock_guard<std::mutex> lock(friction_mutex_);
    mu_ = a.mu;
    xi_ = a.xi;
  }
  feedback_.mu = a.mu;
  feedback_.xi = a.xi;
  return a;
}

PivotExecutor::ExecutedPivot PivotExecutor::executePivot(double angle, const PlanPivot::Response& action,
                                                        GoalRun& run) {
  ReachPlan reach;
  if (run.combined) reach = planCombinedReach(angle, action, run);
  const ReachPlan* combined = run.combined ? &reach : nullptr;
  const PivotMotion motion = preparePivot(angle, action, combined);
  if (combined) approach(reach, run);
  const Stage1Outcome accelerated = stage1Accelerate(motion, combined);
  const Stage2Outcome stopped = stage2Release(motion, accelerated.released);
  stage3Rotate(action, stopped, motion.arm_stop_duration);
  ExecutedPivot out;
  out.cruise = accelerated.cruise;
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
  // runAttempt): what the estimator needs to tell a slip in the closed grip from friction.
  if (motion.profile.ramp_time > 0.0)
    out.stop = out.stop.withRamp(std::abs(delivered.value) / motion.profile.ramp_time,
                                 settings_.gripper_mapping.distanceFromPercent(settings_.grip_percent));
  // The stop as the joints did it (the release model the estimator fits with).
  const double measured = measuredStopDeceleration(stopped.samples, delivered.value);
  const double resolution = stopResolution(stopped.samples);
  out.stop.deceleration = reportedStopDeceleration(measured, expected.deceleration, delivered.value, resolution);
  ROS_INFO("executor: stop deceleration %.0f rad/s^2 (measured %.0f from %zu joint states %.1f ms apart, expected %.0f)",
           out.stop.deceleration, measured, stopped.samples.size(), resolution * 1e3, expected.deceleration);
  return out;
}

PivotExecutor::PivotMotion PivotExecutor::preparePivot(double angle, const PlanPivot::Response& action,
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
    throw Aborted{"stage 1 needs " + fmt(travel) + " m of travel at " + fmt(m.velocity.linearSpeed()) +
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
    throw Aborted{std::string("stage 1 cannot be checked: ") + e.what()};
  }
  if (!c.feasible)
    throw Aborted{"theta_dot_0 = " + fmt(initial_velocity) + " rad/s at " + fmt(m.angle) +
                  " rad is not deliverable from the current pose: " + describe(c, kinematics_)};
  m.envelope_law = true;
  m.profile.ramp_time = c.ramp_time;
  m.arm_stop_duration = c.stop_time;
  stage1_setup_.tip_T_pivot = m.tip_T_pivot;
}

PivotExecutor::Stage1Outcome PivotExecutor::stage1Accelerate(const PivotMotion& m, const ReachPlan* reach) {
  // Stage 1: ramp up to the planned velocity and cruise; the fingers start opening during the
  // cruise when they need longer than the stop to reach d*.
  setStage(PivotFeedback::STAGE_ACCELERATING);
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
      throw Aborted{"the joint limits bind in stage 1: only " + fmt(100.0 * scale, 3) + " % of theta_dot_0 = " +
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
  setStage(PivotFeedback::STAGE_RELEASING);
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

void PivotExecutor::stage3Rotate(const PlanPivot::Response& action, const Stage2Outcome& stopped,
                                 double arm_stop_duration) {
  // Stage 3: the tool turns freely. Where gravity would pull it back once it stops, close the
  // fingers at the predicted stop time (paper Sec. IV-A.3).
  setStage(PivotFeedback::STAGE_ROTATING);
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

void PivotExecutor::onToolAngle(const ToolAngle::ConstPtr& msg) {
  if (!msg->detected || !std::isfinite(msg->angle)) return;
  std::lock_guard<std::mutex> lock(angles_mutex_);
  const double t = msg->header.stamp.toSec();
  angles_.push_back({t, msg->angle});
  while (!angles_.empty() && angles_.front().time < t - 10.0) angles_.pop_front();
}

double PivotExecutor::cruiseAngleOf(const ExecutedPivot& pivot) {
  const CruiseWindow& w = pivot.cruise;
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

FrictionEstimate PivotExecutor::addObservation(double start, const PlanPivot::Response& action,
                                               const StopProfile& stop, const InPlaneGravity& gravity, double observed) {
  AddObservation srv;
  auto& o = srv.request.observation;
  o.header.stamp = ros::Time::now();
  o.header.frame_id = settings_.pivot_frame;
  o.start_angle = start;
  o.initial_velocity = action.initial_velocity;
  o.finger_distance = action.finger_distance;
  o.gravity = gravity.g_p;
  o.gravity_direction = gravity.direction;
  o.observed_angle = observed;
  o.weight = 1.0;
  o.stop_deceleration = stop.deceleration;
  o.stop_turn_share = stop.turn_share;
  o.stop_along_share = stop.along_share;
  o.ramp_acceleration = stop.ramp_acceleration;
  o.grip_distance = stop.grip_distance;
  o.release_angle_measured = std::isfinite(stop.release_angle);
  o.release_angle = o.release_angle_measured ? stop.release_angle : 0.0;
  const AddObservation out =
      callService(observation_client_, srv, settings_.timeouts.estimate, "the friction estimator (add_observation)");
  if (!out.response.success)
    throw Aborted{"the estimator refused the observation: " + clipEchoed(out.response.message, kEchoedMessage)};
  return out.response.estimate;
}

void PivotExecutor::grip() {
  const double from = fingerDistanceNow();
  const double to = settings_.gripper_mapping.distanceFromPercent(settings_.grip_percent);
  arm_.gripperGo(settings_.grip_percent);
  const Eigen::VectorXd hold = currentJoints();
  // The fingers stop on the tool (not at the commanded percent), so wait the travel time.
  holdFor(hold, settings_.gripper_timing.travelTime(from, to) + 0.05);
  fingers_closed_ = true;
}

void PivotExecutor::returnToStart() {
  setStage(PivotFeedback::STAGE_RESETTING);
  grip();
  moveJoints(settings_.start_pose, resetVelocities(),
             settings_.reset_max_acceleration, "the start pose", nullptr);
}

void PivotExecutor::moveJoints(const Eigen::VectorXd& to, const std::vector<double>& max_velocities,
                               double max_acceleration, const std::string& what, const GoalRun* run) {
  arm_.setPositionSpeedRatio(settings_.position_speed_ratio);
  const Eigen::VectorXd q0 = currentJoints();
  const JointMove move(std::vector<double>(q0.data(), q0.data() + q0.size()),
                       std::vector<double>(to.data(), to.data() + to.size()), max_velocities, max_acceleration);
  if (move.duration() > settings_.timeouts.reset)
    throw Aborted{"the move to " + what + " would take " + fmt(move.duration()) + " s, more than timeouts/reset"};
  followMove(move, move.duration(), to, settings_.moves_in_velocity_mode, what, run);
  arm_.commandPositions(to);
}

// ---- Pivoting while reaching -------------------------------------------------------------------
Eigen::Isometry3d PivotExecutor::targetInBase(const geometry_msgs::PoseStamped& pose) {
  Eigen::Isometry3d frame_T_tip;
  tf2::fromMsg(pose.pose, frame_T_tip);
  // The quaternion passed the goal check within 1e-3 of unit length: make it exact.
  frame_T_tip.linear() = Eigen::Quaterniond(frame_T_tip.linear()).normalized().toRotationMatrix();
  return lookup(settings_.base_frame, pose.header.frame_id) * frame_T_tip;
}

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

ReachPlan PivotExecutor::planCombinedReach(double angle, const PlanPivot::Response& action, GoalRun& run) {
  setStage(PivotFeedback::STAGE_REACHING);
  // Stage 1 by the envelope's law is what the reach plans with (the fixed twist has no checked
  // model of its own at another pose).
  if (envelope_.empty()) throw CombineInfeasible{"pivoting while reaching needs the velocity envelope (envelope/enabled)"};
  const Stage1Setup setup = reachStage1Setup(action);
  const ReachSettings reach = reachSettings();
  ReachPlan plan;
  try {
    plan = planReach(kinematics_, currentJoints(), run.base_T_target, setup, angle, action.initial_velocity, reach);
  } catch (const std::invalid_argument& e) {
    throw Aborted{std::string("the reach cannot be planned: ") + e.what()};
  }
  if (!plan.feasible) throw CombineInfeasible{plan.reason};
  run.target_joints = plan.target;
  ROS_INFO("executor: reach: %.2f s to the via point (%.2f rad/s^2; grip torque up to %.4f N m), stage 1 "
           "%.3f s into the target pose, blended over the last %.3f s of the approach (IK error %.2g m)",
           plan.approach_duration, plan.approach_acceleration, plan.approach_grip_torque,
           plan.final_segment.stopTime(), plan.blend_time, plan.ik_error.position);
  return plan;
}

void PivotExecutor::approach(const ReachPlan& plan, const GoalRun& run) {
  // Velocity mode, so that the arm follows the trajectory closely enough to hand over to stage 1
  // while it still moves (position mode trails it by ~0.1 rad at 0.85 rad/s and comes to rest
  // 0.1-0.3 s after its end). The tool is held by friction only; the trajectory bounds what it
  // feels (planReach checked it). Without a blend the arm settles at the via point first.
  const JointMove move = reachApproach(plan);
  followMove(move, move.duration() - plan.blend_time, plan.via, true, "the reach's via point", &run);
}

void PivotExecutor::followMove(const JointMove& move, double hand_over, const Eigen::VectorXd& to, bool velocity,
                               const std::string& what, const GoalRun* run) {
  constexpr double kGain = 10.0;          // 1/s; a 10 ms old joint state leaves the loop well damped
  constexpr double kMaxCorrection = 0.2;  // rad/s of pull per joint
  const auto vec = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
  };
  const bool settle = hand_over >= move.duration();
  const ros::WallTime start = ros::WallTime::now();
  ros::Rate rate(velocity ? settings_.command_rate : 100.0);
  double next_feedback = 0.0;
  while (true) {
    checkCancelAndFaults();
    const double t = (ros::WallTime::now() - start).toSec();
    const BaxterArm::JointSnapshot now = arm_.joints();
    const double error = (now.position - to).cwiseAbs().maxCoeff();
    if (run && run->reach && t >= next_feedback) {
      feedback_.pose_distance = poseError(kinematics_.forward(now.position), run->base_T_target).position;
      publishFeedback();
      next_feedback = t + 0.1;
    }
    if (t >= hand_over &&
        (!settle || (error < settings_.start_pose_tolerance && now.velocity.cwiseAbs().maxCoeff() < 0.05)))
      break;
    if (t > settings_.timeouts.reset)
      throw Aborted{"the arm did not reach " + what + " within " + fmt(settings_.timeouts.reset) +
                    " s (largest joint error " + fmt(error) + " rad)"};
    // The tool is held by friction only, so the arm must never lunge at a distant target: position
    // mode gets the trajectory's next waypoint (the last is the target itself), velocity mode its
    // velocity and a pull towards it.
    const Eigen::VectorXd q_ref = vec(move.at(std::min(t, move.duration())));
    if (velocity) {
      const Eigen::VectorXd pull = (kGain * (q_ref - now.position)).cwiseMax(-kMaxCorrection).cwiseMin(kMaxCorrection);
      arm_.commandVelocities(vec(move.velocityAt(std::min(t, move.duration()))) + pull);
    } else {
      arm_.commandPositions(q_ref);
    }
    rate.sleep();
  }
}

ReachSettings PivotExecutor::reachSettings() const {
  ReachSettings reach;
  reach.max_velocity = settings_.reach_max_velocity;
  reach.joint_velocities = reachVelocities();
  reach.max_acceleration = settings_.reach_max_acceleration;
  reach.max_duration = settings_.timeouts.reset;
  reach.max_blend = settings_.reach_max_blend;
  reach.gravity = Eigen::Vector3d(0.0, 0.0, -settings_.gravity);
  // The start pose as a second IK seed: the configuration found from the current joints is not
  // always the one nearest to them, nor found at all when that search ends at a joint limit.
  reach.ik_seeds = {settings_.start_pose};
  return reach;
}

std::vector<double> PivotExecutor::resetVelocities() const {
  return jointVelocityLimits(settings_.reset_max_velocity, settings_.reset_max_wrist_velocity);
}

std::vector<double> PivotExecutor::reachVelocities() const {
  return jointVelocityLimits(settings_.reach_max_velocity, settings_.reach_max_wrist_velocity);
}

std::vector<double> PivotExecutor::jointVelocityLimits(double arm, double wrist) const {
  // Chain order s0 s1 e0 e1 w0 w1 w2: the wrist's motors are more than twice as fast (URDF 4 rad/s
  // against 1.5).
  std::vector<double> v(static_cast<std::size_t>(kinematics_.dof()), arm);
  for (std::size_t i = 4; i < v.size(); ++i) v[i] = wrist;
  return v;
}

Stage1Setup PivotExecutor::reachStage1Setup(const PlanPivot::Response& action) {
  Stage1Setup setup = stage1_setup_;
  setup.start_pose = settings_.start_pose;
  setup.tip_T_pivot = lookup(settings_.tip_link, settings_.pivot_frame);
  setup.stage1.cruise_time = stage1CruiseTime(releaseAt(action.finger_distance));
  return setup;
}

void PivotExecutor::fallBack(double angle, const PlanPivot::Response& action, const std::string& why, GoalRun& run) {
  FallbackOption rtp, ptr;
  if (envelope_.empty()) {
    // Stage 1 away from the start pose has no checked model without the envelope's law.
    rtp.problem = "stage 1 away from the start pose needs the velocity envelope";
    ptr.feasible = true;
  } else {
    const Stage1Setup setup = reachStage1Setup(action);
    const ReachSettings reach = reachSettings();
    const Eigen::VectorXd now = currentJoints();
    try {
      rtp = planReachThenPivot(kinematics_, now, run.base_T_target, setup, angle, action.initial_velocity, reach);
      ptr = planPivotThenReach(kinematics_, now, run.base_T_target, setup, angle, action.initial_velocity,
                               resetVelocities(),
                               settings_.reset_max_acceleration, reach);
    } catch (const std::invalid_argument& e) {
      throw Aborted{std::string("the fallback cannot be planned: ") + e.what()};
    }
  }
  run.fallback = chooseFallback(rtp, ptr);
  run.result.fallback = toString(run.fallback);
  const auto seconds = [](const FallbackOption& o) { return o.feasible ? fmt(o.motion_time, 3) + " s of moves" : o.problem; };
  ROS_WARN("executor: cannot pivot while reaching (%s); reach then pivot: %s; pivot then reach: %s: %s", why.c_str(),
           seconds(rtp).c_str(), seconds(ptr).c_str(),
           run.fallback == ReachFallback::kNone ? "neither" : toString(run.fallback).c_str());
  switch (run.fallback) {
    case ReachFallback::kNone:
      throw Aborted{"cannot pivot while reaching the target pose (" + why + "), nor reach it and pivot there (" +
                    rtp.problem + "), nor pivot at the start pose and reach it then (" + ptr.problem + ")"};
    case ReachFallback::kReachThenPivot:
      run.target_joints = rtp.target;
      reachTargetPose(run);
      break;
    case ReachFallback::kPivotThenReach:
      returnToStart();
      break;
  }
}

void PivotExecutor::prepareNextAttempt(GoalRun& run) {
  if (run.combined) return;
  if (run.fallback != ReachFallback::kReachThenPivot) {
    returnToStart();
    return;
  }
  reachTargetPose(run);
}

void PivotExecutor::reachTargetPose(GoalRun& run) {
  setStage(PivotFeedback::STAGE_REACHING);
  grip();
  moveToTargetJoints(run);
}

void PivotExecutor::moveToTargetJoints(GoalRun& run) {
  moveJoints(run.target_joints, reachVelocities(), settings_.reach_max_acceleration, "the target pose", &run);
}

void PivotExecutor::finishReach(GoalRun& run) {
  setStage(PivotFeedback::STAGE_REACHING);
  PoseError e = poseError(kinematics_.forward(currentJoints()), run.base_T_target);
  if (run.target_joints.size() == 0 || (!run.combined && run.fallback != ReachFallback::kReachThenPivot)) {
    // Pivoted at the start pose (the fallback), or reached the angle before any reach: move there now.
    const IkSolution ik = solvePoseIk(kinematics_, currentJoints(), run.base_T_target, IkSettings());
    if (!ik.converged) throw Aborted{"the target pose is out of reach (IK ends " + fmt(ik.error.position) + " m / " +
                                     fmt(ik.error.orientation) + " rad from it)"};
    run.target_joints = ik.q;
  }
  if (e.position > settings_.reach_correct_position || e.orientation > settings_.reach_correct_orientation) {
    ROS_INFO("executor: the gripper is %.2f mm / %.4f rad from the target pose: a last move onto it",
             1e3 * e.position, e.orientation);
    // Closed on the tool after the last observation already: waiting for the fingers again is idle time.
    if (!fingers_closed_) grip();
    moveToTargetJoints(run);
    e = poseError(kinematics_.forward(currentJoints()), run.base_T_target);
  }
  run.result.combined = run.combined;
  run.result.pose_position_error = e.position;
  run.result.pose_orientation_error = e.orientation;
  feedback_.pose_distance = e.position;
  publishFeedback();
  if (e.position > settings_.reach_position_tolerance || e.orientation > settings_.reach_orientation_tolerance)
    throw Aborted{"the gripper ended " + fmt(e.position) + " m / " + fmt(e.orientation) +
                  " rad from the target pose (reach/position_tolerance, reach/orientation_tolerance)"};
}

// ---- Helpers -----------------------------------------------------------------------------------
void PivotExecutor::checkCancelAndFaults() {
  if (cancel_requested_) throw Preempted{};
  std::string why;
  if (!arm_.enabled(&why)) throw Aborted{why};
  const double age = arm_.jointStateAge();
  if (age > settings_.timeouts.joint_states)
    throw Aborted{"joint states stopped arriving on /robot/joint_states (none for " + fmt(age, 3) + " s)"};
}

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

template <typename Service>
Service PivotExecutor::callService(ros::ServiceClient& client, const Service& request, double timeout,
                                   const std::string& what) {
  auto future = startServiceCall(client, request);
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(timeout);
  const BaxterArm::JointSnapshot now = arm_.joints();
  int cycle = 0;
  while (future.wait_for(std::chrono::milliseconds(10)) != std::future_status::ready) {
    checkCancelAndFaults();
    if (ros::WallTime::now() > until) throw Aborted{what + " did not answer within " + fmt(timeout) + " s"};
    if (cycle++ % 5 == 0 && !now.stamp.isZero()) arm_.commandPositions(now.position);
  }
  const ServiceOutcome<Service> outcome = future.get();
  if (!outcome.called) throw Aborted{what + " is not available (" + client.getService() + ")"};
  return outcome.service;
}

Eigen::VectorXd PivotExecutor::currentJoints() {
  const double age = arm_.jointStateAge();
  if (age > settings_.timeouts.joint_states)
    throw Aborted{"joint states stopped arriving on /robot/joint_states (none for " + fmt(age, 3) + " s)"};
  return arm_.joints().position;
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

Eigen::Isometry3d PivotExecutor::lookup(const std::string& target, const std::string& source) {
  try {
    return tf2::transformToEigen(tf_buffer_.lookupTransform(target, source, ros::Time(0), ros::Duration(0.5)));
  } catch (const tf2::TransformException& e) {
    throw Aborted{"no transform " + target + " -> " + source + ": " + e.what()};
  }
}

void PivotExecutor::setStage(uint8_t stage) {
  feedback_.stage = stage;
  feedback_.stage_name = stageName(stage);
  stage_log_.emplace_back(feedback_.stage_name, ros::WallTime::now());
  {
    std::lock_guard<std::mutex> lock(goal_mutex_);
    active_status_ = "attempt " + formatNumber(feedback_.attempt) + ", " + feedback_.stage_name;
    active_stage_ = feedback_.stage_name;
  }
  publishFeedback();
}

std::string PivotExecutor::stageTimes() const {
  const ros::WallTime now = ros::WallTime::now();
  std::string s;
  for (std::size_t i = 0; i < stage_log_.size(); ++i) {
    const ros::WallTime end = i + 1 < stage_log_.size() ? stage_log_[i + 1].second : now;
    s += (i > 0 ? ", " : "") + stage_log_[i].first + " " + fmt((end - stage_log_[i].second).toSec(), 3) + " s";
  }
  if (!stage_log_.empty()) s += "; total " + fmt((now - stage_log_.front().second).toSec(), 3) + " s";
  return s;
}

void PivotExecutor::publishFeedback() {
  GoalHandle gh;
  {
    std::lock_guard<std::mutex> lock(goal_mutex_);
    gh = active_;
  }
  gh.publishFeedback(feedback_);
}

double PivotExecutor::fingerDistanceNow() const {
  const double percent = arm_.gripperPercent();
  return settings_.gripper_mapping.distanceFromPercent(std::isfinite(percent) ? percent : settings_.grip_percent);
}

}  // namespace baxter_pivoting
