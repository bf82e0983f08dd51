#include "baxter_pivoting/execution/pivot_session.h"

#include <cmath>
#include <exception>
#include <limits>

#include "baxter_pivoting/util/format.h"
#include "session_text.h"

namespace baxter_pivoting {

using session_text::formatted;
using session_text::kEchoedMessage;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PlannedPivot plannedPivot(const PlanAnswer& a) {
  PlannedPivot p;
  return copyPlannedAction(a, p);
}
}  // namespace

const char* stageName(PivotStage stage) {
  switch (stage) {
    case PivotStage::kMeasuring: return "measuring";
    case PivotStage::kPlanning: return "planning";
    case PivotStage::kAccelerating: return "stage 1 accelerating";
    case PivotStage::kReleasing: return "stage 2 releasing";
    case PivotStage::kRotating: return "stage 3 rotating";
    case PivotStage::kObserving: return "observing";
    case PivotStage::kEstimating: return "estimating";
    case PivotStage::kResetting: return "resetting";
    case PivotStage::kReaching: return "reaching";
    case PivotStage::kStartup: return "start-up checks";
  }
  return "unknown";
}

const char* stateName(SessionState state) {
  switch (state) {
    case SessionState::kStartup: return "startup";
    case SessionState::kResetting: return "resetting";
    case SessionState::kReaching: return "reaching";
    case SessionState::kMeasuring: return "measuring";
    case SessionState::kPlanning: return "planning";
    case SessionState::kPivoting: return "pivoting";
    case SessionState::kObserving: return "observing";
    case SessionState::kEstimating: return "estimating";
    case SessionState::kCorrecting: return "correcting";
    case SessionState::kDone: return "done";
  }
  return "unknown";
}

std::string fallbackName(ReachStrategy s) {
  switch (s) {
    case ReachStrategy::kReachThenPivot: return toString(ReachFallback::kReachThenPivot);
    case ReachStrategy::kPivotThenReach: return toString(ReachFallback::kPivotThenReach);
    default: return toString(ReachFallback::kNone);
  }
}

SessionFeedback::SessionFeedback() : pose_distance(kNaN) {}
SessionOutcome::SessionOutcome() : pose_position_error(kNaN), pose_orientation_error(kNaN) {}

PivotSession::PivotSession(PivotSessionPorts& ports, PivotSessionSettings settings)
    : ports_(ports), settings_(std::move(settings)), angle_(kNaN), pose_position_error_(kNaN),
      pose_orientation_error_(kNaN), grasp_(settings_.grasp) {}

// ---- Thread-safe ---------------------------------------------------------------------------------
void PivotSession::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  // The goal stops at its next check, which may fall in the next stage: the result names the
  // stage the cancel arrived in.
  if (!cancel_) cancelled_during_ = stage_name_;
  cancel_ = true;
}

bool PivotSession::cancelRequested() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cancel_;
}

void PivotSession::throwIfCancelled() const {
  if (cancelRequested()) throw SessionCancelled{};
}

std::string PivotSession::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return "attempt " + formatNumber(status_attempt_) + ", " + stage_name_;
}

std::string PivotSession::stageNow() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stage_name_;
}

void PivotSession::enterStage(PivotStage stage) {
  feedback_.stage = stage;
  stage_log_.emplace_back(stageName(stage), ports_.now());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stage_name_ = stageName(stage);
    status_attempt_ = feedback_.attempt;
  }
  publishFeedback();
}

void PivotSession::estimatePublished(double mu, double xi, bool identified, unsigned observations_used) {
  std::lock_guard<std::mutex> lock(friction_mutex_);
  mu_ = mu;
  xi_ = xi;
  identified_ = identified;
  estimate_distances_.estimateChanged(observations_used);
}

bool PivotSession::hasKeptObservation() const {
  std::lock_guard<std::mutex> lock(friction_mutex_);
  return !kept_.empty();
}

std::string PivotSession::stageTimes() const {
  const double now = ports_.now();
  std::string s;
  for (std::size_t i = 0; i < stage_log_.size(); ++i) {
    const double end = i + 1 < stage_log_.size() ? stage_log_[i + 1].second : now;
    s += (i > 0 ? ", " : "") + stage_log_[i].first + " " + formatShort(end - stage_log_[i].second, 3) + " s";
  }
  if (!stage_log_.empty()) s += "; total " + formatShort(now - stage_log_.front().second, 3) + " s";
  return s;
}

// ---- The goal ------------------------------------------------------------------------------------
void PivotSession::begin(const SessionGoal& goal) {
  goal_ = goal;
  state_ = SessionState::kStartup;
  reach_ = goal.reach;
  target_.reset();
  target_joints_.resize(0);
  attempt_ = 1;
  reached_ = false;
  log_.clear();
  tried_.clear();
  angle_ = kNaN;
  pending_.reset();
  reach_limit_.clear();
  pose_position_error_ = pose_orientation_error_ = kNaN;
  delivered_note_.clear();
  feedback_ = SessionFeedback();
  std::lock_guard<std::mutex> lock(mutex_);
  cancel_ = false;
  cancelled_during_.clear();
  stage_name_ = stageName(PivotStage::kStartup);
  status_attempt_ = 1;
}

SessionOutcome PivotSession::run() {
  stage_log_ = {{stageName(PivotStage::kStartup), ports_.now()}};
  {
    std::lock_guard<std::mutex> lock(friction_mutex_);
    feedback_.mu = mu_;
    feedback_.xi = xi_;
  }
  const ResolvedGoal& g = goal_.goal;
  info(formatted("goal %.4f rad (tolerance %.4f, up to %u attempts)", g.target_angle, g.tolerance, g.max_attempts));
  try {
    while (state_ != SessionState::kDone) {
      // A cancel that arrived outside a port's wait is seen here, before the next state.
      throwIfCancelled();
      state_ = step(state_);
    }
  } catch (const SessionCancelled&) {
    recordPending();
    std::string stage;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stage = cancelled_during_.empty() ? stage_name_ : cancelled_during_;
    }
    return finish(SessionOutcome::kPreempted, "cancelled during " + stage + "; arm stopped, tool gripped");
  } catch (const SessionAborted& a) {
    recordPending();
    return finish(SessionOutcome::kAborted, "aborted during " + stageNow() + ": " + a.message);
  } catch (const std::exception& e) {
    recordPending();
    return finish(SessionOutcome::kAborted, "aborted during " + stageNow() + ": " + e.what());
  }
  const std::string attempts = formatNumber(log_.size()) + " attempt(s)";
  if (reached_)
    return finish(SessionOutcome::kSucceeded, "reached " + formatShort(angle_) + " rad (target " + formatShort(g.target_angle) +
                                                  " +- " + formatShort(g.tolerance) + ") in " + attempts);
  return finish(SessionOutcome::kAborted, "not within " + formatShort(g.tolerance) + " rad of " + formatShort(g.target_angle) +
                                              " after " + attempts + "; final angle " + formatShort(angle_) + " rad");
}

SessionOutcome PivotSession::finish(SessionOutcome::End end, const std::string& message) {
  state_ = SessionState::kDone;
  SessionOutcome out;
  out.end = end;
  out.message = message + delivered_note_;
  out.attempts = log_;
  out.final_angle = angle_;
  // After a lost tool the angle is unknown (NaN), not the attempt's start.
  if (end != SessionOutcome::kSucceeded) out.final_angle = log_.empty() ? feedback_.current_angle : log_.back().observed_angle;
  out.target = target_;
  out.combined = isCombined(reach_) && target_.has_value();
  out.reach_limit = reach_limit_;
  out.fallback = fallbackName(reach_);
  out.pose_position_error = pose_position_error_;
  out.pose_orientation_error = pose_orientation_error_;
  return out;
}

SessionState PivotSession::step(SessionState state) {
  switch (state) {
    case SessionState::kStartup: return startup();
    case SessionState::kResetting:
      enterStage(PivotStage::kResetting);
      ports_.resetToStart();
      return SessionState::kMeasuring;
    case SessionState::kReaching:
      enterStage(PivotStage::kReaching);
      ports_.moveToJoints(target_joints_, true);
      return SessionState::kMeasuring;
    case SessionState::kMeasuring: return measuring();
    case SessionState::kPlanning: return planning();
    case SessionState::kPivoting: return pivoting();
    case SessionState::kObserving: return observing();
    case SessionState::kEstimating: return estimating();
    case SessionState::kCorrecting: return correcting();
    case SessionState::kDone: break;
  }
  return SessionState::kDone;
}

SessionState PivotSession::startup() {
  ports_.prepare();
  startGrasp();
  deliverKept();
  feedback_.attempt = 1;
  if (!hasTargetPose(reach_)) return SessionState::kResetting;
  // Combined: each attempt's reach starts where the arm is (the first from wherever the client
  // left it, later ones from the target pose), so there is no return to the start pose.
  target_ = ports_.locateTarget();
  return SessionState::kMeasuring;
}

SessionState PivotSession::measuring() {
  const ResolvedGoal& goal = goal_.goal;
  feedback_.attempt = attempt_;
  // Measure theta (the tool still); done when it is there already.
  enterStage(PivotStage::kMeasuring);
  const AngleMeasurement m = ports_.measure();
  if (m.success && !std::isfinite(m.angle)) throw SessionAborted{"measure_angle returned a non-finite angle"};
  if (!m.success)
    throw SessionAborted{"the tool angle could not be measured: " + clipEchoed(m.message, kEchoedMessage)};
  angle_ = m.angle;
  feedback_.current_angle = m.angle;
  publishFeedback();
  updateGrasp(&m.grasp);
  if (GoalRegion{goal.target_angle, goal.tolerance}.contains(m.angle)) {
    reached_ = true;
    return hasTargetPose(reach_) ? SessionState::kCorrecting : SessionState::kDone;
  }
  return SessionState::kPlanning;
}

SessionState PivotSession::planning() {
  // Plan (theta_dot_0*, d*) under the latest estimate, for the plane of rotation where stage 1
  // ends: the target pose's when combined (its pivot plane may be tilted), else the start pose's.
  gravity_ = ports_.gravity(isCombined(reach_) ? &*target_ : nullptr);
  enterStage(PivotStage::kPlanning);
  std::vector<double> tried;
  {
    std::lock_guard<std::mutex> lock(friction_mutex_);
    tried = estimate_distances_.together(tried_);
  }
  updateGrasp(nullptr);
  plan_grasp_ = grasp_.state();
  plan_ = plan(angle_, gravity_, tried);
  tried_.push_back(plan_.finger_distance);
  feedback_.initial_velocity = plan_.initial_velocity;
  feedback_.finger_distance = plan_.finger_distance;
  return SessionState::kPivoting;
}

PlanAnswer PivotSession::requestPlan(double angle, const InPlaneGravity& gravity, const std::vector<double>& away_from,
                                     bool closest) {
  const ResolvedGoal& goal = goal_.goal;
  PlanRequest r;
  r.current_angle = planningStartAngle(angle, settings_.min_target, goal.tolerance, goal.target_angle);
  r.target_angle = goal.target_angle;
  r.tolerance = goal.tolerance;
  r.gravity = gravity.g_p;
  r.gravity_direction = gravity.direction;
  r.method = settings_.plan_method;
  r.explore_away_from = away_from;
  r.closest_if_unreachable = closest;
  r.grasp_radius = plan_grasp_.radius;
  r.grasp_d0 = plan_grasp_.d0;
  // The attempts left bound the plan: a longer one that keeps the tool only where it fits.
  r.max_steps = static_cast<int>(goal.max_attempts >= attempt_ ? goal.max_attempts - attempt_ + 1 : 1);
  return ports_.plan(r);
}

PlanAnswer PivotSession::plan(double angle, const InPlaneGravity& gravity, const std::vector<double>& tried) {
  bool identified;
  {
    std::lock_guard<std::mutex> lock(friction_mutex_);
    identified = identified_;
  }
  // An estimate not yet identified may be far off (the paper's guess): a target it cannot reach
  // is approached as closely as it allows, and the observation corrects it.
  const bool closest = settings_.closest_if_unreachable && !identified;
  PlanAnswer a = requestPlan(angle, gravity, {}, closest);
  if (!a.success) throw SessionAborted{"the planner found no action: " + clipEchoed(a.message, kEchoedMessage)};
  if (a.steps_to_goal == kUnreachable)
    ports_.log(LogLevel::kWarn, a.message + " (friction not yet identified: pivoting to learn it)");
  // Identification: a pivot at another finger distance, when it is as short a plan and nearly as
  // likely to succeed (the order: algorithm1.h). Q-learning has no such choice (the planner
  // refuses explore_away_from); then the plain answer stands.
  if (needsIdentification(settings_.vary_finger_distance, identified)) {
    IdentificationProbe probe(plannedPivot(a), tried, settings_.gripper.closed_distance,
                              settings_.max_probability_loss, settings_.max_contact_loss);
    while (!probe.finished()) {
      const PlanAnswer candidate = requestPlan(angle, gravity, probe.awayFrom(), closest);
      if (probe.offer(plannedPivot(candidate))) {
        info(formatted("friction not yet identified: d %.4f m instead of %.4f m (P(contact loss) %.4f instead of "
                       "%.4f; %s)", candidate.finger_distance, a.finger_distance, candidate.contact_loss_probability,
                       a.contact_loss_probability, candidate.message.c_str()));
        a = candidate;
      }
    }
  }
  // With the envelope, it alone bounds theta_dot_0 (per angle and direction, tolerantly), and only
  // where it was computed: at the start pose. Combined, stage 1 is checked into the target pose;
  // reaching then pivoting, from it.
  const bool envelope = !settings_.envelope.empty();
  const double cap = envelope ? std::numeric_limits<double>::infinity() : settings_.max_initial_velocity;
  const bool at_start_pose = !isCombined(reach_) && reach_ != ReachStrategy::kReachThenPivot;
  std::string problem = plannedPivotProblem(plannedPivot(a), cap, settings_.gripper);
  if (problem.empty() && at_start_pose) problem = envelopeProblem(settings_.envelope, angle, a.initial_velocity);
  if (!problem.empty()) throw SessionAborted{problem};
  {
    std::lock_guard<std::mutex> lock(friction_mutex_);
    mu_ = a.mu;
    xi_ = a.xi;
  }
  feedback_.mu = a.mu;
  feedback_.xi = a.xi;
  return a;
}

SessionState PivotSession::pivoting() {
  // Stages 1-3. The observation carries the velocity the arm delivered (the limits may have scaled it).
  try {
    executed_ = ports_.executePivot(angle_, plan_, isCombined(reach_) ? &*target_ : nullptr);
  } catch (const CombineInfeasible& c) {
    tried_.pop_back();
    return fallBack(c.reason);
  }
  if (executed_.reach_target.size() > 0) target_joints_ = executed_.reach_target;
  // The pivot is executed: it counts, and is recorded, whatever happens to its observation (the
  // observed angle stays NaN and the estimate the plan's until they are known).
  AttemptEntry entry;
  entry.attempt = attempt_;
  entry.target_angle = goal_.goal.target_angle;
  entry.tolerance = goal_.goal.tolerance;
  entry.start_angle = angle_;
  entry.initial_velocity = executed_.initial_velocity;
  entry.finger_distance = plan_.finger_distance;
  entry.gravity = gravity_.g_p;
  entry.predicted_angle = plan_.predicted_angle;
  entry.observed_angle = kNaN;
  entry.mu = plan_.mu;
  entry.xi = plan_.xi;
  pending_ = entry;
  const double release = executed_.stop.release_angle;
  if (std::isfinite(release))
    info(formatted("in the cruise the tool was at %.4f rad (%+.4f from the start)", release, release - angle_));
  return SessionState::kObserving;
}

SessionState PivotSession::fallBack(const std::string& why) {
  // Nothing has moved yet: when the goal allows it, reach then pivot or pivot then reach; this
  // attempt starts over where the pivot happens (its plane's gravity, a new measurement).
  reach_limit_ = why;
  if (reach_ != ReachStrategy::kCombineOrFallBack) {
    reach_ = ReachStrategy::kInfeasible;
    throw SessionAborted{"cannot pivot while reaching the target pose: " + why};
  }
  reach_ = ReachStrategy::kInfeasible;
  const std::pair<FallbackOption, FallbackOption> options = ports_.planFallbacks(angle_, plan_, *target_);
  const FallbackOption& rtp = options.first;
  const FallbackOption& ptr = options.second;
  const ReachFallback order = chooseFallback(rtp, ptr);
  const auto seconds = [](const FallbackOption& o) { return o.feasible ? formatShort(o.motion_time, 3) + " s of moves" : o.problem; };
  ports_.log(LogLevel::kWarn, "cannot pivot while reaching (" + why + "); reach then pivot: " + seconds(rtp) +
                                  "; pivot then reach: " + seconds(ptr) + ": " +
                                  (order == ReachFallback::kNone ? "neither" : toString(order)));
  switch (order) {
    case ReachFallback::kNone:
      throw SessionAborted{"cannot pivot while reaching the target pose (" + why + "), nor reach it and pivot there (" +
                           rtp.problem + "), nor pivot at the start pose and reach it then (" + ptr.problem + ")"};
    case ReachFallback::kReachThenPivot:
      reach_ = ReachStrategy::kReachThenPivot;
      target_joints_ = rtp.target;
      return SessionState::kReaching;
    case ReachFallback::kPivotThenReach:
      reach_ = ReachStrategy::kPivotThenReach;
      return SessionState::kResetting;
  }
  return SessionState::kDone;
}

SessionState PivotSession::observing() {
  // Measure where the tool stopped, then hold it for the estimate and the reset.
  enterStage(PivotStage::kObserving);
  const AngleMeasurement m = ports_.measure();
  if (m.success && !std::isfinite(m.angle)) throw SessionAborted{"measure_angle returned a non-finite angle"};
  if (!m.success) {
    // The camera works but the tool is not where the fingers hold it: a lost tool, not a camera fault.
    if (failedObservationMeansLostTool(m.message))
      throw SessionAborted{"tool lost: no tag after the pivot (" + clipEchoed(m.message, kEchoedMessage) + ")"};
    throw SessionAborted{"the tool angle could not be measured after the pivot: " +
                         clipEchoed(m.message, kEchoedMessage)};
  }
  AttemptEntry& entry = *pending_;
  entry.observed_angle = m.angle;
  entry.reached = GoalRegion{entry.target_angle, entry.tolerance}.contains(m.angle);
  angle_ = m.angle;
  feedback_.current_angle = m.angle;
  updateGrasp(&m.grasp);  // for the next plan: this attempt's observation keeps the grasp it was planned with
  ports_.grip();
  return SessionState::kEstimating;
}

void PivotSession::updateGrasp(const GraspOffsetReading* reading) {
  if (!settings_.measure_grasp) return;
  // The rests so far first: they were taken with the grasp believed until now, and a reading that
  // finds the grasp moved then sets them aside with it.
  bool changed = grasp_.addContacts(ports_.takeContactSamples());
  logGraspNote();
  if (reading) changed = grasp_.observeRadius(*reading) || changed;
  if (reading) logGraspNote();
  // The node hears of a changed grasp, and of news about it (a measurement that agrees, or why
  // none is used), so that /pivot/grasp always says what the session believes and why.
  if (changed || grasp_.state().message != published_grasp_) {
    settings_.envelope = ports_.useGrasp(grasp_.state());
    published_grasp_ = grasp_.state().message;
  }
}

void PivotSession::logGraspNote() {
  // A measurement the grasp cannot use is worth a warning: the configuration stands in for it.
  if (grasp_.note().empty() || grasp_.note() == grasp_note_) return;
  ports_.log(grasp_.noteWarns() ? LogLevel::kWarn : LogLevel::kInfo, "grasp: " + grasp_.note());
  grasp_note_ = grasp_.note();
}

SessionState PivotSession::nextAttempt() {
  // Back to where the next pivot starts: nothing when combined (each reach starts where the arm
  // is), the pose with reach then pivot, else the start pose.
  ++attempt_;
  if (isCombined(reach_)) return SessionState::kMeasuring;
  if (reach_ == ReachStrategy::kReachThenPivot) return SessionState::kReaching;
  return SessionState::kResetting;
}

SessionState PivotSession::correcting() {
  // The gripper moved to (or corrected onto) the target pose, the pose error in the result.
  enterStage(PivotStage::kReaching);
  PoseError e = ports_.poseError(*target_);
  if (target_joints_.size() == 0 || (!isCombined(reach_) && reach_ != ReachStrategy::kReachThenPivot)) {
    // Pivoted at the start pose (the fallback), or reached the angle before any reach: move there now.
    const IkSolution ik = ports_.solveIk(*target_);
    if (!ik.converged)
      throw SessionAborted{"the target pose is out of reach (IK ends " + formatShort(ik.error.position) + " m / " +
                           formatShort(ik.error.orientation) + " rad from it)"};
    target_joints_ = ik.q;
  }
  if (e.position > settings_.reach_correct_position || e.orientation > settings_.reach_correct_orientation) {
    info(formatted("the gripper is %.2f mm / %.4f rad from the target pose: a last move onto it", 1e3 * e.position,
                   e.orientation));
    // Closed on the tool after the last observation already: waiting for the fingers again is idle time.
    ports_.moveToJoints(target_joints_, false);
    e = ports_.poseError(*target_);
  }
  pose_position_error_ = e.position;
  pose_orientation_error_ = e.orientation;
  feedback_.pose_distance = e.position;
  publishFeedback();
  if (e.position > settings_.reach_position_tolerance || e.orientation > settings_.reach_orientation_tolerance)
    throw SessionAborted{"the gripper ended " + formatShort(e.position) + " m / " + formatShort(e.orientation) +
                         " rad from the target pose (reach/position_tolerance, reach/orientation_tolerance)"};
  return SessionState::kDone;
}

}  // namespace baxter_pivoting
