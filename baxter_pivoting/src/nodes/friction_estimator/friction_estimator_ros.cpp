// The friction_estimator node's wrapper (see friction_estimator_ros.h). A thin translator: the
// fit lives in the core (friction_estimator.h).
#include "friction_estimator_ros.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "baxter_pivoting/estimator/friction_observation_store.h"
#include "baxter_pivoting/ros/params.h"
#include "friction_estimator_settings.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {
FrictionObservation fromMsg(const PivotObservation& m, double default_stop_deceleration) {
  FrictionObservation o;
  o.start_angle = m.start_angle;
  o.initial_velocity = m.initial_velocity;
  o.finger_distance = m.finger_distance;
  o.gravity = {m.gravity, m.gravity_direction};
  o.observed_angle = m.observed_angle;
  o.weight = m.weight == 0.0 ? 1.0 : m.weight;
  o.stop_deceleration = m.stop_deceleration == 0.0 ? default_stop_deceleration : m.stop_deceleration;
  // 0 and 0 (a client that sends no split): the whole push across the tool.
  o.stop_turn_share = m.stop_turn_share;
  o.stop_along_share = m.stop_along_share;
  // 0 (a client that does not report stage 1's ramp): the grip taken to hold during it.
  o.ramp_acceleration = m.ramp_acceleration;
  o.grip_distance = m.grip_distance;
  o.release_angle = m.release_angle_measured ? m.release_angle : std::numeric_limits<double>::quiet_NaN();
  // 0 (a client that does not measure the grasp): the configured tool's.
  o.grasp_radius = m.grasp_radius;
  o.grasp_d0 = m.grasp_d0;
  return o;
}

}  // namespace

FrictionEstimatorSettings FrictionEstimatorRos::loadSettings(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  ParamReader private_params(pnh);
  FrictionEstimatorSettings s = loadFrictionEstimatorSettings(nh, private_params);
  // A private key nothing read is a typo or a stale setting: refuse it rather than run without it.
  private_params.refuseUnknownKeys();
  return s;
}

FrictionEstimatorRos::FrictionEstimatorRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : FrictionEstimatorRos(nh, pnh, loadSettings(nh, pnh)) {}

FrictionEstimatorRos::FrictionEstimatorRos(ros::NodeHandle nh, ros::NodeHandle pnh, const FrictionEstimatorSettings& s)
    : nh_(nh),
      estimator_(s.config),
      file_(s.observations_file),
      default_stop_deceleration_(s.default_stop_deceleration),
      configured_finger_sigma_(s.config.finger_sigma) {
  if (!file_.empty()) restoreFromFile(pnh);
  const ObservationLimits& l = estimator_.config().limits;
  ROS_INFO("friction_estimator: refusing observations beyond %g rad/s, d outside [%g, %g] m, angles outside "
           "[%g, %g] rad, weights above %g",
           l.max_initial_velocity, l.min_finger_distance, l.max_finger_distance, l.min_angle, l.max_angle,
           l.max_weight);
  friction_pub_ = nh_.advertise<FrictionEstimate>("friction", 1, /*latch=*/true);
  observations_pub_ = nh_.advertise<PivotObservation>("observations", 100);
  replay_srv_ = nh_.advertiseService("replay_observations", &FrictionEstimatorRos::onReplay, this);
  add_srv_ = nh_.advertiseService("add_observation", &FrictionEstimatorRos::onAdd, this);
  reset_srv_ = nh_.advertiseService("reset_friction", &FrictionEstimatorRos::onReset, this);
  grasp_sub_ = nh_.subscribe("grasp", 1, &FrictionEstimatorRos::onGrasp, this);
  publish();
  ROS_INFO_STREAM("friction_estimator: " << estimator_.estimate().message);
}

/// Loads the observations file if it exists (a malformed one, or one holding an observation the
/// limits refuse, stops the node naming the line: better than overwriting a tool's data), or
/// creates it, so that a bad path fails now and not later.
void FrictionEstimatorRos::restoreFromFile(const ros::NodeHandle& pnh) {
  try {
    if (std::ifstream(file_).good()) {
      const StoredFriction stored = loadFrictionObservations(file_);
      checkStoredObservations(file_, stored, estimator_);
      for (const auto& skipped : estimator_.restore(stored.prior_mu, stored.prior_xi, stored.observations))
        ROS_WARN_STREAM("friction_estimator: " << file_ << ": skipped " << skipped);
      ROS_INFO_STREAM("friction_estimator: restored " << estimator_.observations().size() << " observation(s) from "
                                                      << file_);
    }
    save();
  } catch (const std::exception& e) {
    throw ParameterError("parameter " + pnh.resolveName("observations_file") + ": " + e.what());
  }
}

void FrictionEstimatorRos::save() {
  if (file_.empty()) return;
  saveFrictionObservations(file_, {estimator_.priorMu(), estimator_.priorXi(), estimator_.observations()});
}

/// Saves, but a failed write must not undo the update: it is reported in `message`.
void FrictionEstimatorRos::saveReporting(std::string* message) {
  try {
    save();
  } catch (const ObservationStoreError& e) {
    ROS_ERROR_STREAM("friction_estimator: " << e.what());
    *message += std::string(" (not saved: ") + e.what() + ")";
  }
}

/// The executor's grasp (/pivot/grasp): the finger error its gripper's rests show, when larger than
/// the configured one, weighs every observation from now on.
void FrictionEstimatorRos::onGrasp(const Grasp::ConstPtr& msg) {
  const double sigma = std::isfinite(msg->finger_sigma) ? std::max(configured_finger_sigma_, msg->finger_sigma)
                                                        : configured_finger_sigma_;
  if (sigma == estimator_.config().finger_sigma) return;
  try {
    estimator_.setFingerSigma(sigma);
  } catch (const std::invalid_argument& e) {
    ROS_WARN_STREAM("friction_estimator: the grasp's finger error " << msg->finger_sigma << " m not used: " << e.what());
    return;
  }
  ROS_INFO("friction_estimator: weighing the observations with a finger error of %g m per go (the gripper's rests; "
           "configured %g m): %s", sigma, configured_finger_sigma_, estimator_.estimate().message.c_str());
  publish();
}

FrictionEstimate FrictionEstimatorRos::toMsg() const {
  const FrictionFit& f = estimator_.estimate();
  FrictionEstimate m;
  m.header.stamp = ros::Time::now();
  m.mu = f.mu;
  m.xi = f.xi;
  for (int i = 0; i < 4; ++i) m.covariance[i] = f.covariance[i];
  m.rms = f.rms;
  m.observations_used = static_cast<uint32_t>(f.observations_used);
  m.observations_rejected = static_cast<uint32_t>(estimator_.rejectedCount());
  m.converged = f.converged;
  m.identified = !f.rank_deficient;
  m.message = f.message;
  m.xi_coulomb_only = f.xi_coulomb_only;
  return m;
}

void FrictionEstimatorRos::publish() { friction_pub_.publish(toMsg()); }

/// One observation (add_observation). Returns success and sets `message`.
bool FrictionEstimatorRos::handle(const PivotObservation& msg, std::string* message) {
  const FrictionObservation o = fromMsg(msg, default_stop_deceleration_);
  // Every field the fit uses, so that a surprising estimate can be traced to what it was given.
  ROS_INFO("friction_estimator: observation: %.4f -> %.4f rad, theta_dot_0 %.3f rad/s, d %.5f m, in the cruise %.4f "
           "rad, stop %.1f rad/s^2 (shares %.3f, %.3f), ramp %.1f at %.5f m, grasp r %.4f d0 %.5f, weight %g",
           o.start_angle, o.observed_angle, o.initial_velocity, o.finger_distance, o.release_angle,
           o.stop_deceleration, o.stop_turn_share, o.stop_along_share, o.ramp_acceleration, o.grip_distance,
           o.grasp_radius, o.grasp_d0, o.weight);
  const auto result = estimator_.add(o);
  switch (result.verdict) {
    case FrictionEstimator::Verdict::kInvalid:
      *message = "invalid observation: " + result.reason + "; estimate unchanged";
      return false;
    case FrictionEstimator::Verdict::kRejected:
      *message = "observation rejected: " + result.reason + "; estimate unchanged";
      publish();  // the rejected count changed
      return false;
    case FrictionEstimator::Verdict::kAccepted:
      break;
  }
  *message = estimator_.estimate().message;
  saveReporting(message);
  observations_pub_.publish(msg);
  publish();
  return true;
}

bool FrictionEstimatorRos::onAdd(AddObservation::Request& req, AddObservation::Response& res) {
  res.success = handle(req.observation, &res.message);
  res.estimate = toMsg();
  if (res.success) {
    ROS_INFO_STREAM("friction_estimator: " << res.message);
  } else {
    ROS_WARN_STREAM("friction_estimator: " << res.message);
  }
  return true;
}

bool FrictionEstimatorRos::onReplay(ReplayObservations::Request& req, ReplayObservations::Response& res) {
  std::vector<FrictionObservation> batch;
  batch.reserve(req.observations.size());
  for (const auto& m : req.observations) batch.push_back(fromMsg(m, default_stop_deceleration_));
  const auto results = estimator_.addBatch(batch);
  res.used = 0;
  res.refused = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (results[i].verdict == FrictionEstimator::Verdict::kAccepted) {
      ++res.used;
      observations_pub_.publish(req.observations[i]);
    } else {
      ++res.refused;
      res.reasons.push_back(formatNumber(i) + ": " + results[i].reason);
    }
  }
  res.success = res.used > 0 || req.observations.empty();
  res.message = "replay of " + formatNumber(req.observations.size()) + " observation(s): " +
                formatNumber(res.used) + " used, " + formatNumber(res.refused) + " refused; " +
                estimator_.estimate().message;
  if (res.used > 0) saveReporting(&res.message);
  publish();
  res.estimate = toMsg();
  if (res.refused > 0) {
    ROS_WARN_STREAM("friction_estimator: " << res.message << " (first refused: " << res.reasons.front() << ")");
  } else {
    ROS_INFO_STREAM("friction_estimator: " << res.message);
  }
  return true;
}

bool FrictionEstimatorRos::onReset(ResetFriction::Request& req, ResetFriction::Response& res) {
  res.success = false;
  if (req.mu == 0.0 && req.xi == 0.0) {
    estimator_.reset();
    res.success = true;
    res.message = "reset to the configured prior";
  } else if (!(std::isfinite(req.mu) && std::isfinite(req.xi) && req.mu > 0.0 && req.xi > 0.0)) {
    // One of the two given, or a negative/NaN value: an incomplete reset, refused.
    res.message = "reset refused: give both mu and xi > 0 for a new prior, or both 0 for the configured prior (got mu " +
                  formatNumber(req.mu) + ", xi " + formatNumber(req.xi) + "); estimate unchanged";
  } else {
    try {
      estimator_.reset(req.mu, req.xi);
      res.success = true;
      res.message = "reset to the new prior";
    } catch (const std::invalid_argument& e) {
      res.message = std::string("reset refused: ") + e.what() + "; estimate unchanged";
    }
  }
  if (res.success) {
    saveReporting(&res.message);
    publish();
    ROS_INFO_STREAM("friction_estimator: " << res.message);
  } else {
    ROS_WARN_STREAM("friction_estimator: " << res.message);
  }
  res.estimate = toMsg();
  return true;
}

}  // namespace baxter_pivoting
