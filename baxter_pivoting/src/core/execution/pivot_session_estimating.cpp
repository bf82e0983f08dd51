// The pivot session's estimating state and the observations it keeps (see pivot_session.h): each
// pivot's observation goes to the estimator; one the estimator could not take is kept and
// delivered, oldest first, at the next goal's start, so nothing measured is lost. And what the
// session believes of the grasp when grasp/measure changes between goals.
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include "baxter_pivoting/execution/pivot_session.h"
#include "baxter_pivoting/util/format.h"
#include "session_text.h"

namespace baxter_pivoting {

using session_text::formatted;
using session_text::kEchoedMessage;

void PivotSession::deliverKept() {
  std::vector<FrictionObservation> kept;
  {
    std::lock_guard<std::mutex> lock(friction_mutex_);
    kept = kept_;
  }
  if (kept.empty()) return;
  std::size_t delivered = 0, refused = 0;
  std::string problem;
  for (const FrictionObservation& o : kept) {
    const EstimateAnswer a = ports_.addObservation(o);
    if (a.status == EstimateAnswer::kUnavailable) {
      problem = a.message;
      break;
    }
    if (a.status == EstimateAnswer::kAccepted) accepted(a, o.finger_distance);
    if (a.status == EstimateAnswer::kRefused) {
      ++refused;
      ports_.log(LogLevel::kWarn, "the estimator refused a kept observation: " + clipEchoed(a.message, kEchoedMessage));
    }
    ++delivered;
    // Taken off the list at once: a cancel or fault during the next delivery must not send it twice.
    std::lock_guard<std::mutex> lock(friction_mutex_);
    kept_.erase(kept_.begin());
  }
  const std::string n = formatNumber(delivered);
  if (delivered > 0)
    delivered_note_ = "; " + n + " observation(s) of an earlier goal, kept while the estimator was unavailable, " +
                      (delivered == 1 ? "was" : "were") + " delivered at this goal's start" +
                      (refused > 0 ? " (" + formatNumber(refused) + " refused)" : "");
  if (!problem.empty()) {
    delivered_note_ += "; " + formatNumber(kept.size() - delivered) + " observation(s) of an earlier goal still kept (" +
                       problem + ")";
    ports_.log(LogLevel::kWarn, "kept observations not delivered: " + problem);
  }
  if (!delivered_note_.empty()) info(delivered_note_.substr(2));
}

SessionState PivotSession::estimating() {
  // Refit mu, xi: the planner uses the new estimate from its next call.
  enterStage(PivotStage::kEstimating);
  AttemptEntry& entry = *pending_;
  FrictionObservation o;
  o.start_angle = entry.start_angle;
  o.initial_velocity = executed_.initial_velocity;
  o.finger_distance = plan_.finger_distance;
  o.gravity = gravity_;
  o.observed_angle = entry.observed_angle;
  o.weight = 1.0;
  o.stop_deceleration = executed_.stop.deceleration;
  o.stop_turn_share = executed_.stop.turn_share;
  o.stop_along_share = executed_.stop.along_share;
  o.ramp_acceleration = executed_.stop.ramp_acceleration;
  o.grip_distance = executed_.stop.grip_distance;
  o.release_angle = executed_.stop.release_angle;
  o.grasp_radius = plan_grasp_.radius;
  o.grasp_d0 = plan_grasp_.d0;
  const EstimateAnswer estimate = ports_.addObservation(o);
  if (estimate.status == EstimateAnswer::kUnavailable) {
    // Nothing measured is lost: the estimator gets it at the next goal's start.
    {
      std::lock_guard<std::mutex> lock(friction_mutex_);
      kept_.push_back(o);
    }
    throw SessionAborted{estimate.message + "; the pivot's observation is kept and goes to the estimator at the "
                                            "next goal's start"};
  }
  if (estimate.status == EstimateAnswer::kRefused) {
    // A landing the estimator cannot use (beyond its measurable range; "moved backwards" as a
    // camera reads a whole turn) still says where the tool is: the estimate stays as it was and
    // the goal goes on from the measured angle while attempts are left (the planner's Coulomb
    // bound keeps a not yet identified estimate's next steps inside its grid). Before, the goal
    // aborted on it.
    ports_.log(LogLevel::kWarn, "the estimator refused the observation of attempt " + formatNumber(attempt_) + " (" +
                                    clipEchoed(estimate.message, kEchoedMessage) +
                                    "): the estimate stays, the goal goes on from the measured angle");
    const AttemptEntry done = entry;
    recordPending();
    if (done.reached) {
      reached_ = true;
      return hasTargetPose(reach_) ? SessionState::kCorrecting : SessionState::kDone;
    }
    if (attempt_ >= goal_.goal.max_attempts || !std::isfinite(done.observed_angle))
      throw SessionAborted{"the estimator refused the observation: " + clipEchoed(estimate.message, kEchoedMessage)};
    return nextAttempt();
  }
  entry.mu = feedback_.mu = estimate.mu;
  entry.xi = feedback_.xi = estimate.xi;
  accepted(estimate, plan_.finger_distance);
  publishFeedback();
  const AttemptEntry done = entry;
  recordPending();
  info(formatted("attempt %u: %.4f -> %.4f rad (predicted %.4f) with %.3f rad/s, d %.5f m; mu %.5g xi %.4g",
                 done.attempt, done.start_angle, done.observed_angle, plan_.predicted_angle, plan_.initial_velocity,
                 plan_.finger_distance, done.mu, done.xi));
  if (done.reached) {
    reached_ = true;
    return hasTargetPose(reach_) ? SessionState::kCorrecting : SessionState::kDone;
  }
  if (attempt_ >= goal_.goal.max_attempts) return SessionState::kDone;
  return nextAttempt();
}

void PivotSession::accepted(const EstimateAnswer& estimate, double finger_distance) {
  std::lock_guard<std::mutex> lock(friction_mutex_);
  identified_ = estimate.identified;
  estimate_distances_.accepted(finger_distance, estimate.observations_used);
}

void PivotSession::recordPending() {
  if (!pending_) return;
  log_.push_back(*pending_);
  pending_.reset();
}

void PivotSession::setMeasureGrasp(bool measure) {
  if (measure == settings_.measure_grasp) return;
  settings_.measure_grasp = measure;
  if (measure) {
    ports_.takeContactSamples();  // the gripper's rests while off are not measurements of this grasp
    return;
  }
  // As at a start with grasp/measure false: the configured tool, nothing measured.
  grasp_ = GraspBelief(settings_.grasp);
  grasp_note_.clear();
  grasp_reset_ = true;
}

void PivotSession::startGrasp() {
  if (grasp_reset_) {
    grasp_reset_ = false;
    info("grasp: measurement off (grasp/measure false): the configured tool from this goal on");
  }
  // The node's table for the grasp believed now (for a node that fetches it, its first use).
  settings_.envelope = ports_.useGrasp(grasp_.state());
  published_grasp_ = grasp_.state().message;
}

}  // namespace baxter_pivoting
