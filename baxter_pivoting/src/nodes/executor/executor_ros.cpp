// The executor node's ROS side: the action server around the core PivotSession (Algorithm 1's
// attempt loop), and the session's ports as service calls, tf and topics. What drives Baxter (the
// start-up checks, stages 1-3, the reach and the joint moves) is in executor_robot.cpp. Every wait
// is a loop of command cycles that checks for a cancel and for faults, so a goal ends (preempted or
// aborted, arm stopped, tool gripped) within a bounded time whatever fails.
#include "executor_ros.h"

#include <tf2_eigen/tf2_eigen.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "async_service_call.h"
#include "baxter_pivoting/AddObservation.h"
#include "baxter_pivoting/GetVelocityEnvelope.h"
#include "baxter_pivoting/Grasp.h"
#include "baxter_pivoting/MeasureAngle.h"
#include "baxter_pivoting/PlanPivot.h"
#include "baxter_pivoting/planner/pivot_planner.h"
#include "baxter_pivoting/ros/envelope_msg.h"
#include "baxter_pivoting/ros/envelope_params.h"
#include "executor_core_settings.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {


PivotExecutor::PivotExecutor(ros::NodeHandle& nh, const ExecutorSettings& settings, ArmKinematics kinematics)
    : nh_(nh),
      settings_(settings),
      kinematics_(std::move(kinematics)),
      arm_(nh_, settings.side, kinematics_.jointNames(), settings.grasp_settle_time),
      motions_(*this, armMotionSettings(settings_)),
      stages_(motions_, kinematics_, envelope_, loadStage1Setup(nh_, startPose(settings_)), stagesSettings(settings_)),
      tf_listener_(tf_buffer_),
      session_(*this, sessionSettings(settings_, envelope_)),
      reconfigure_(ros::NodeHandle("~"), settings_),
      server_(nh_, "pivot", false) {
  requireEnvelope(nh_);
  // The table the planner plans within, from the planner (useGrasp): never a second computation.
  envelope_client_ = nh_.serviceClient<GetVelocityEnvelope>("velocity_envelope");
  measure_client_ = nh_.serviceClient<MeasureAngle>("measure_angle");
  plan_client_ = nh_.serviceClient<PlanPivot>("plan");
  observation_client_ = nh_.serviceClient<AddObservation>("add_observation");
  friction_sub_ = nh_.subscribe("friction", 1, &PivotExecutor::onFriction, this);
  angle_sub_ = nh_.subscribe("tool_angle", 50, &PivotExecutor::onToolAngle, this);
  grasp_pub_ = nh_.advertise<Grasp>("grasp", 1, true);
  publishGrasp(session_.grasp());
  server_.registerGoalCallback([this](GoalHandle gh) { onGoal(gh); });
  server_.registerCancelCallback([this](GoalHandle gh) { onCancel(gh); });
  server_.start();
  ROS_INFO("executor: action server %s ready (side %s)", nh_.resolveName("pivot").c_str(), settings_.side.c_str());
}

PivotExecutor::~PivotExecutor() {
  session_.cancel();
  if (worker_.joinable()) worker_.join();
}

// ---- Action callbacks (spinner threads) --------------------------------------------------------
void PivotExecutor::onGoal(GoalHandle gh) {
  std::lock_guard<std::mutex> lock(goal_mutex_);
  PivotResult rejected;
  if (busy_) {
    rejected.message = "rejected: a goal is already active (" + session_.status() + "); cancel it first";
    ROS_WARN("executor: %s", rejected.message.c_str());
    gh.setRejected(rejected, rejected.message);
    return;
  }
  const auto& g = *gh.getGoal();
  PivotGoalRequest request{g.target_angle, g.tolerance, g.max_attempts, g.side};
  SessionGoal goal;
  const ExecutorLiveSettings live = reconfigure_.current();  // as reconfigured until now, for this whole goal
  goal.goal = resolveGoal(request, settings_.limits, live.default_tolerance, live.default_max_attempts);
  std::string pose_problem;
  if (goal.goal.valid && !g.target_pose.header.frame_id.empty()) {
    const auto& p = g.target_pose.pose;
    pose_problem = targetPoseProblem(g.target_pose.header.frame_id, Eigen::Vector3d(p.position.x, p.position.y, p.position.z),
                                     Eigen::Vector4d(p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w),
                                     g.reach_mode);
    goal.reach = g.reach_mode == PivotGoal::REACH_MAY_FALL_BACK ? ReachStrategy::kCombineOrFallBack
                                                                : ReachStrategy::kMustCombine;
  }
  if (!goal.goal.valid || !pose_problem.empty()) {
    rejected.message = "rejected: " + (goal.goal.valid ? pose_problem : goal.goal.reason);
    ROS_WARN("executor: %s", rejected.message.c_str());
    gh.setRejected(rejected, rejected.message);
    return;
  }
  if (worker_.joinable()) worker_.join();  // the previous goal's thread has already sent its result
  session_.setMeasureGrasp(live.measure_grasp);
  busy_ = true;
  active_ = gh;
  goal_msg_ = g;
  session_.begin(goal);
  gh.setAccepted("accepted");
  std::ostringstream label;
  label << "g" << std::fixed << std::setprecision(3) << ros::WallTime::now().toSec();
  worker_ = std::thread(&PivotExecutor::runGoal, this, gh, label.str());
}

void PivotExecutor::onCancel(GoalHandle gh) {
  std::lock_guard<std::mutex> lock(goal_mutex_);
  if (busy_ && gh == active_) session_.cancel();
}

void PivotExecutor::onFriction(const FrictionEstimate::ConstPtr& msg) {
  session_.estimatePublished(msg->mu, msg->xi, msg->identified, msg->observations_used);
}

// ---- One goal (its own thread) -----------------------------------------------------------------------
void PivotExecutor::runGoal(GoalHandle gh, std::string label) {
  feedback_ = PivotFeedback();
  feedback_.stage_name = stageName(PivotStage::kStartup);
  feedback_.pose_distance = std::numeric_limits<double>::quiet_NaN();
  fingers_closed_ = false;  // unknown until this goal grips
  target_.reset();
  const SessionOutcome outcome = session_.run();
  finishGoal(gh, outcome, label);
}

void PivotExecutor::finishGoal(GoalHandle& gh, const SessionOutcome& outcome, const std::string& label) {
  PivotResult result;
  AttemptLog log(label);
  for (const AttemptEntry& e : outcome.attempts) {
    log.add(e);
    result.records.push_back(toAttemptRecord<AttemptRecord>(e));
  }
  result.attempts = static_cast<uint32_t>(outcome.attempts.size());
  result.success = outcome.end == SessionOutcome::kSucceeded;
  result.final_angle = outcome.final_angle;
  if (!result.success) {
    stopArm();
    try {
      arm_.gripperGo(settings_.grip_percent);
    } catch (...) {
    }
  }
  result.message = outcome.message;
  result.combined = outcome.combined;
  result.reach_limit = outcome.reach_limit;
  result.fallback = outcome.fallback;
  result.pose_position_error = outcome.pose_position_error;
  result.pose_orientation_error = outcome.pose_orientation_error;
  if (outcome.target && !std::isfinite(result.pose_position_error)) {
    // Where the gripper ended, also when the goal did not succeed (a cancel mid-reach, a miss).
    const BaxterArm::JointSnapshot now = arm_.joints();
    if (!now.stamp.isZero() && now.position.allFinite()) {
      const PoseError e = baxter_pivoting::poseError(kinematics_.forward(now.position), *outcome.target);
      result.pose_position_error = e.position;
      result.pose_orientation_error = e.orientation;
    }
  }
  if (!settings_.csv_path.empty() && !log.entries().empty()) {
    std::string error;
    if (!log.appendCsv(settings_.csv_path, &error)) ROS_WARN("executor: attempt records not written: %s", error.c_str());
  }
  ROS_INFO("executor: %s", result.message.c_str());
  ROS_INFO("executor: time by stage: %s", session_.stageTimes().c_str());
  {
    std::lock_guard<std::mutex> lock(goal_mutex_);
    busy_ = false;
  }
  switch (outcome.end) {
    case SessionOutcome::kSucceeded: gh.setSucceeded(result, result.message); break;
    case SessionOutcome::kPreempted: gh.setCanceled(result, result.message); break;
    case SessionOutcome::kAborted: gh.setAborted(result, result.message); break;
  }
}

// ---- The session's ports -----------------------------------------------------------------------------
double PivotExecutor::now() { return ros::WallTime::now().toSec(); }

void PivotExecutor::log(LogLevel level, const std::string& line) {
  if (level == LogLevel::kWarn)
    ROS_WARN("executor: %s", line.c_str());
  else
    ROS_INFO("executor: %s", line.c_str());
}

void PivotExecutor::publish(const SessionFeedback& f) {
  feedback_.attempt = f.attempt;
  feedback_.stage = f.stage == PivotStage::kStartup ? 0 : static_cast<uint8_t>(f.stage);
  feedback_.stage_name = stageName(f.stage);
  feedback_.current_angle = f.current_angle;
  feedback_.initial_velocity = f.initial_velocity;
  feedback_.finger_distance = f.finger_distance;
  feedback_.mu = f.mu;
  feedback_.xi = f.xi;
  if (std::isfinite(f.pose_distance)) feedback_.pose_distance = f.pose_distance;
  publishFeedback();
}

void PivotExecutor::waitForHelpers() {
  // A goal right after start-up may come before the planner (which computes the velocity envelope
  // first), the tag node or the estimator offer their services, or while a respawned one restarts:
  // wait for each within its call timeout. One that disappears later, mid-goal, still aborts the
  // goal at once naming it (callService).
  const std::pair<ros::ServiceClient*, double> helpers[] = {{&measure_client_, settings_.timeouts.measure},
                                                           {&plan_client_, settings_.timeouts.plan},
                                                           {&envelope_client_, settings_.timeouts.plan},
                                                           {&observation_client_, settings_.timeouts.estimate}};
  for (const auto& h : helpers) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(h.second);
    while (!h.first->exists()) {
      check();
      if (ros::WallTime::now() > until)
        throw SessionAborted{h.first->getService() + " is not available after " + formatShort(h.second) + " s"};
      ros::WallDuration(0.05).sleep();
    }
  }
}

VelocityEnvelope PivotExecutor::fetchEnvelope(double radius) {
  // The plans for this grasp lie within the planner's table for it (PlanRequest grasp_radius): stage 1
  // is driven by that table, not by a second computation that could differ.
  GetVelocityEnvelope srv;
  srv.request.grasp_radius = radius;
  const GetVelocityEnvelope::Response r =
      callService(envelope_client_, srv, settings_.timeouts.plan, "the planner (velocity_envelope)").response;
  if (!r.success) throw SessionAborted{"the planner has no velocity envelope for the grasp r " + formatNumber(radius) +
                                       " m: " + r.message};
  VelocityEnvelope envelope;
  try {
    envelope = envelopeFromMsg(r.envelope);
  } catch (const std::invalid_argument& e) {
    throw SessionAborted{std::string("the planner's velocity envelope is malformed: ") + e.what()};
  }
  if (envelope.empty())
    throw SessionAborted{"the planner plans without a velocity envelope (its envelope/enabled is false), but the "
                         "executor drives stage 1 by the envelope's law"};
  return envelope;
}

Eigen::Isometry3d PivotExecutor::locateTarget() {
  target_ = targetInBase(goal_msg_.target_pose);
  ROS_INFO("executor: target pose (%.3f, %.3f, %.3f) m in %s", target_->translation().x(), target_->translation().y(),
           target_->translation().z(), settings_.base_frame.c_str());
  return *target_;
}

AngleMeasurement PivotExecutor::measure() {
  MeasureAngle srv;
  srv.request.timeout = settings_.timeouts.measure;
  // The tag node bounds its own wait; a margin on top covers a node that does not answer at all.
  const MeasureAngle out =
      callService(measure_client_, srv, settings_.timeouts.measure + 2.0, "the tag angle node (measure_angle)");
  AngleMeasurement m{static_cast<bool>(out.response.success), out.response.angle, out.response.message, {}};
  m.grasp.measured = out.response.grasp_measured;
  m.grasp.tag_distance = out.response.tag_distance;
  m.grasp.radius = out.response.grasp_radius;
  m.grasp.sigma = out.response.grasp_radius_sigma;
  m.grasp.message = out.response.grasp_message.empty() ? "the tag node reports no grasp" : out.response.grasp_message;
  return m;
}


InPlaneGravity PivotExecutor::gravity(const Eigen::Isometry3d* target) {
  return target ? gravityAt(*target * lookup(settings_.tip_link, settings_.pivot_frame)) : gravityInPivotFrame();
}

InPlaneGravity PivotExecutor::gravityInPivotFrame() {
  return gravityAt(lookup(settings_.base_frame, settings_.pivot_frame));
}

InPlaneGravity PivotExecutor::gravityAt(const Eigen::Isometry3d& base_T_pivot) const {
  const Eigen::Vector3d g = base_T_pivot.linear().transpose() * Eigen::Vector3d(0.0, 0.0, -settings_.gravity);
  return planeGravityFromPivotFrame(g.x(), g.y(), settings_.horizontal_threshold);
}

PlanAnswer PivotExecutor::plan(const PlanRequest& from) {
  PlanPivot srv;
  auto& to = srv.request;
  BAXTER_PIVOTING_PLAN_REQUEST_FIELDS(BAXTER_PIVOTING_COPY_FIELD)
  const PlanPivot::Response r = callService(plan_client_, srv, settings_.timeouts.plan, "the planner (plan)").response;
  PlanAnswer a;
  copyPlannedAction(r, a);
  a.predicted_angle = r.predicted_angle;
  a.held_at_stop = r.held_at_stop;
  a.mu = r.mu;
  a.xi = r.xi;
  return a;
}

EstimateAnswer PivotExecutor::addObservation(const FrictionObservation& from) {
  AddObservation srv;
  auto& o = srv.request.observation;
  o.header.stamp = ros::Time::now();
  o.header.frame_id = settings_.pivot_frame;
  o.start_angle = from.start_angle;
  o.initial_velocity = from.initial_velocity;
  o.finger_distance = from.finger_distance;
  o.gravity = from.gravity.g_p;
  o.gravity_direction = from.gravity.direction;
  o.observed_angle = from.observed_angle;
  o.weight = from.weight;
  o.stop_deceleration = from.stop_deceleration;
  o.stop_turn_share = from.stop_turn_share;
  o.stop_along_share = from.stop_along_share;
  o.ramp_acceleration = from.ramp_acceleration;
  o.grip_distance = from.grip_distance;
  o.release_angle_measured = std::isfinite(from.release_angle);
  o.release_angle = o.release_angle_measured ? from.release_angle : 0.0;
  o.grasp_radius = from.grasp_radius;
  o.grasp_d0 = from.grasp_d0;
  const std::string what = "the friction estimator (add_observation)";
  bool unavailable = false;
  const AddObservation out = callService(observation_client_, srv, settings_.timeouts.estimate, what, &unavailable);
  EstimateAnswer a;
  if (unavailable) {
    a.status = EstimateAnswer::kUnavailable;
    a.message = what + " is not available (" + observation_client_.getService() + ")";
    return a;
  }
  a.status = out.response.success ? EstimateAnswer::kAccepted : EstimateAnswer::kRefused;
  a.message = out.response.message;
  a.mu = out.response.estimate.mu;
  a.xi = out.response.estimate.xi;
  a.identified = out.response.estimate.identified;
  a.observations_used = out.response.estimate.observations_used;
  return a;
}

PoseError PivotExecutor::poseError(const Eigen::Isometry3d& target) {
  return baxter_pivoting::poseError(kinematics_.forward(joints().position), target);
}

IkSolution PivotExecutor::solveIk(const Eigen::Isometry3d& target) {
  return solvePoseIk(kinematics_, joints().position, target, IkSettings());
}

// ---- The tool angles, tf and the service calls -------------------------------------------------------
void PivotExecutor::onToolAngle(const ToolAngle::ConstPtr& msg) {
  if (!msg->detected || !std::isfinite(msg->angle)) return;
  std::lock_guard<std::mutex> lock(angles_mutex_);
  const double t = msg->header.stamp.toSec();
  angles_.push_back({t, msg->angle});
  while (!angles_.empty() && angles_.front().time < t - 10.0) angles_.pop_front();
}

Eigen::Isometry3d PivotExecutor::targetInBase(const geometry_msgs::PoseStamped& pose) {
  Eigen::Isometry3d frame_T_tip;
  tf2::fromMsg(pose.pose, frame_T_tip);
  // The quaternion passed the goal check within 1e-3 of unit length: make it exact.
  frame_T_tip.linear() = Eigen::Quaterniond(frame_T_tip.linear()).normalized().toRotationMatrix();
  return lookup(settings_.base_frame, pose.header.frame_id) * frame_T_tip;
}

template <typename Service>
Service PivotExecutor::callService(ros::ServiceClient& client, const Service& request, double timeout,
                                   const std::string& what, bool* unavailable) {
  auto future = startServiceCall(client, request);
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(timeout);
  const BaxterArm::JointSnapshot now = arm_.joints();
  int cycle = 0;
  while (future.wait_for(std::chrono::milliseconds(10)) != std::future_status::ready) {
    check();
    if (ros::WallTime::now() > until) throw SessionAborted{what + " did not answer within " + formatShort(timeout) + " s"};
    if (cycle++ % 5 == 0 && !now.stamp.isZero()) arm_.commandPositions(now.position);
  }
  const ServiceOutcome<Service> outcome = future.get();
  if (!outcome.called && unavailable) *unavailable = true;
  else if (!outcome.called) throw SessionAborted{what + " is not available (" + client.getService() + ")"};
  return outcome.service;
}

Eigen::Isometry3d PivotExecutor::lookup(const std::string& target, const std::string& source) {
  try {
    return tf2::transformToEigen(tf_buffer_.lookupTransform(target, source, ros::Time(0), ros::Duration(0.5)));
  } catch (const tf2::TransformException& e) {
    throw SessionAborted{"no transform " + target + " -> " + source + ": " + e.what()};
  }
}

void PivotExecutor::publishFeedback() {
  GoalHandle gh;
  {
    std::lock_guard<std::mutex> lock(goal_mutex_);
    gh = active_;
  }
  gh.publishFeedback(feedback_);
}

}  // namespace baxter_pivoting
