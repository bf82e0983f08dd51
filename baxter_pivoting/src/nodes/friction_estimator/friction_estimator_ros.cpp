// The friction_estimator node's wrapper (see friction_estimator_ros.h). A thin translator: the
// fit lives in the core (friction_estimator.h).
#include "friction_estimator_ros.h"

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "baxter_pivoting/estimator/friction_observation_store.h"
#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {

namespace {
FrictionObservation fromMsg(const PivotObservation& m) {
  FrictionObservation o;
  o.start_angle = m.start_angle;
  o.initial_velocity = m.initial_velocity;
  o.finger_distance = m.finger_distance;
  o.gravity = {m.gravity, m.gravity_direction};
  o.observed_angle = m.observed_angle;
  o.weight = m.weight == 0.0 ? 1.0 : m.weight;
  return o;
}

/// What the configuration makes possible for an observation (config/estimator.yaml, limits): the
/// fastest velocity and the state range of the planner the executor asks (its private parameters,
/// when set, so that planner overrides such as planner_v21.yaml carry over), the gripper's range
/// from the shared robot settings.
ObservationLimits loadLimits(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  ObservationLimits l;
  const std::string planner = requireParam<std::string>(pnh, "limits/planner");
  const bool from_planner = !planner.empty() && nh.hasParam(planner + "/velocities/max");
  const ros::NodeHandle source = from_planner ? ros::NodeHandle(nh, planner) : ros::NodeHandle(pnh, "limits");
  const std::string velocity_key = from_planner ? "velocities/max" : "max_initial_velocity";
  const std::string min_key = from_planner ? "states/min" : "min_angle";
  const std::string max_key = from_planner ? "states/max" : "max_angle";
  const double fastest = requireParamInRange(source, velocity_key, 1e-6, 1e6);
  const double margin = requireParamInRange(pnh, "limits/velocity_margin", 0.0, 10.0);
  l.max_initial_velocity = fastest * (1.0 + margin);
  const double angle_margin = requireParamInRange(pnh, "limits/angle_margin", 0.0, 100.0);
  l.min_angle = requireParamInRange(source, min_key, -1e3, 1e3) - angle_margin;
  l.max_angle = requireParamInRange(source, max_key, -1e3, 1e3) + angle_margin;
  l.max_weight = requireParamInRange(pnh, "limits/max_weight", 1e-9, 1e12);
  if (nh.hasParam("gripper/closed_distance")) {
    l.min_finger_distance = requireParamInRange(nh, "gripper/closed_distance", 0.0, 1.0);
    l.max_finger_distance =
        l.min_finger_distance + 100.0 * requireParamInRange(nh, "gripper/metres_per_percent", 1e-9, 1.0);
  }
  return l;
}

}  // namespace

FrictionEstimatorConfig FrictionEstimatorRos::loadConfig(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  FrictionEstimatorConfig c;
  c.tool = loadToolParameters(nh);
  if (pnh.hasParam("prior")) {
    c.prior_mu = requireParamInRange(pnh, "prior/mu", 0.0, 1e6);
    c.prior_xi = requireParamInRange(pnh, "prior/xi", 0.0, 1e6);
  } else {
    const auto shared = loadFriction(nh, "initial_friction");
    c.prior_mu = shared.mu;
    c.prior_xi = shared.xi;
  }
  c.prior_weight = requireParamInRange(pnh, "prior_weight", 1e-9, 1e9);
  const auto centre = requireParam<std::string>(pnh, "prior_centre");
  try {
    c.prior_centre = parsePriorCentre(centre);
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameter " + pnh.resolveName("prior_centre") + ": " + e.what());
  }
  c.mu_min = requireParamInRange(pnh, "bounds/mu_min", 1e-12, 1e6);
  c.mu_max = requireParamInRange(pnh, "bounds/mu_max", 1e-12, 1e6);
  c.xi_min = requireParamInRange(pnh, "bounds/xi_min", 1e-12, 1e9);
  c.xi_max = requireParamInRange(pnh, "bounds/xi_max", 1e-12, 1e9);
  const auto loss = requireParam<std::string>(pnh, "loss/type");
  try {
    c.loss = parseLossType(loss);
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameter " + pnh.resolveName("loss/type") + ": " + e.what());
  }
  c.loss_scale = requireParamInRange(pnh, "loss/scale", 1e-6, 10.0);
  c.angle_sigma = requireParamInRange(pnh, "angle_sigma", 1e-6, 1.0);
  c.max_iterations = requireParam<int>(pnh, "max_iterations");
  if (c.max_iterations < 1 || c.max_iterations > 10000)
    throw ParameterError("parameter " + pnh.resolveName("max_iterations") + " must be in [1, 10000]");
  c.min_rotation = requireParamInRange(pnh, "min_rotation", 0.0, 1.0);
  c.identifiability_log_sigma = optionalParam<double>(pnh, "identifiability_log_sigma", c.identifiability_log_sigma);
  c.limits = loadLimits(nh, pnh);
  try {
    c.validate();  // the cross-checks: bounds ordered, prior inside them
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameters of " + pnh.getNamespace() + ": " + e.what());
  }
  return c;
}

FrictionEstimatorRos::FrictionEstimatorRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), estimator_(loadConfig(nh, pnh)), file_(optionalParam<std::string>(pnh, "observations_file", "")) {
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
  return m;
}

void FrictionEstimatorRos::publish() { friction_pub_.publish(toMsg()); }

/// One observation (add_observation). Returns success and sets `message`.
bool FrictionEstimatorRos::handle(const PivotObservation& msg, std::string* message) {
  const auto result = estimator_.add(fromMsg(msg));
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
  for (const auto& m : req.observations) batch.push_back(fromMsg(m));
  const auto results = estimator_.addBatch(batch);
  res.used = 0;
  res.refused = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (results[i].verdict == FrictionEstimator::Verdict::kAccepted) {
      ++res.used;
      observations_pub_.publish(req.observations[i]);
    } else {
      ++res.refused;
      res.reasons.push_back(std::to_string(i) + ": " + results[i].reason);
    }
  }
  res.success = res.used > 0 || req.observations.empty();
  res.message = "replay of " + std::to_string(req.observations.size()) + " observation(s): " +
                std::to_string(res.used) + " used, " + std::to_string(res.refused) + " refused; " +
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
                  std::to_string(req.mu) + ", xi " + std::to_string(req.xi) + "); estimate unchanged";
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
