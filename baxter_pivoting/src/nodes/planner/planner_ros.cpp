// The planner node's wrapper (see planner_ros.h).
#include "planner_ros.h"

#include <algorithm>
#include <cmath>

#include "baxter_pivoting/ros/envelope_msg.h"
#include "baxter_pivoting/ros/envelope_params.h"
#include "baxter_pivoting/ros/params.h"
#include "baxter_pivoting/ros/release_params.h"
#include "baxter_pivoting/util/format.h"
#include "planner_settings.h"

namespace baxter_pivoting {

VelocityEnvelope PlannerRos::loadEnvelope(const ros::NodeHandle& nh, double radius) {
  if (!envelopeEnabled(nh)) return VelocityEnvelope();
  const std::string side = requireParam<std::string>(nh, "side");
  const std::vector<double> start = requireParam<std::vector<double>>(nh, "start_pose/" + side);
  const VelocityEnvelope envelope = loadVelocityEnvelope(nh, start, radius);
  ROS_INFO("planner: velocity envelope%s over %zu tool angles: theta_dot_0 at most %.2f..%.2f rad/s towards larger, "
           "%.2f..%.2f towards smaller angles",
           radius > 0.0 ? (" for the grasp r " + formatNumber(radius) + " m").c_str() : "", envelope.angles().size(), envelope.minimum(1.0),
           *std::max_element(envelope.maxPositive().begin(), envelope.maxPositive().end()), envelope.minimum(-1.0),
           *std::max_element(envelope.maxNegative().begin(), envelope.maxNegative().end()));
  return envelope;
}

PlannerRos::PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh) {
  const ToolParameters tool = loadToolParameters(nh);
  configured_radius_ = tool.radius;
  const FrictionParameters<double> friction = loadFriction(nh, "initial_friction");
  static_friction_ = loadStaticFriction(nh);
  ParamReader private_params(pnh);
  PlannerConfig config = loadPlannerConfig(nh, private_params);
  // A private key nothing read is a typo or a stale setting: refuse it rather than run without it.
  private_params.refuseUnknownKeys();
  config.mdp.envelope = loadEnvelope(nh);
  const ReleaseBelief release = loadReleaseBelief(nh);
  config.mdp.stop = release.stop;
  config.mdp.stop_from_envelope = release.stop_from_envelope && !config.mdp.envelope.empty();
  try {
    // A measured grasp's r changes J, the coupling and what the arm can give the tool: its envelope.
    const ros::NodeHandle shared = nh;
    planner_ = std::make_unique<GraspPlanners>(config, tool, friction, [shared](const ToolParameters& t) {
      try {
        return loadEnvelope(shared, t.radius);
      } catch (const ParameterError& e) {
        throw std::invalid_argument(e.what());
      }
    });
  } catch (const std::invalid_argument& e) {
    // The core names the setting by its key under the node's namespace.
    throw ParameterError("invalid parameter under " + pnh.getNamespace() + ": " + e.what());
  }
  // The initial friction is a guess until the estimator identifies one (PivotPlanner::setRampSlip).
  planner_->setRampSlip(false);
  // The Coulomb bound follows /pivot/friction's verdict (onFriction): a planner without an
  // estimator plans with the configured friction as given.
  tolerance_ = config.mdp.tolerance;
  planned_pub_ = nh.advertise<PlanAnswered>("planned", 1, true);
  envelope_service_ = nh.advertiseService("velocity_envelope", &PlannerRos::onEnvelope, this);
  service_ = nh.advertiseService("plan", &PlannerRos::onPlan, this);
  friction_sub_ = nh.subscribe("friction", 1, &PlannerRos::onFriction, this);
  const UniformGrid v(config.mdp.velocities, "velocities");
  const std::string stop = config.mdp.stop.isInstantaneous() ? "an instantaneous stop (Eq. 7)"
                           : config.mdp.stop_from_envelope
                               ? std::string("the envelope's stop deceleration per tool angle and direction") +
                                     (config.mdp.envelope.hasStopShares() ? " and its split of theta_dot_0 (turn, along the tool)"
                                                                          : ", the whole push across the tool")
                               : "a stop at " + formatNumber(config.mdp.stop.deceleration) + " rad/s^2";
  const std::string opening = config.mdp.stop.opening_speed > 0.0
                                  ? "; the fingers open at " + formatNumber(config.mdp.stop.opening_speed) +
                                        " m/s under the cruise's curve"
                                  : std::string();
  const std::string ramp = config.mdp.stop_from_envelope && config.mdp.stop.grip_distance > 0.0 &&
                                   config.mdp.envelope.hasRampAccelerations()
                               ? "; stage 1's ramp slips the tool where the grip at " +
                                     formatNumber(config.mdp.stop.grip_distance * 1e3) +
                                     " mm holds less than it, once the estimate is identified"
                               : std::string();
  ROS_INFO("planner: stage 2 modelled with %s (the executor's coupling: %s)%s%s", stop.c_str(),
           toString(release.coupling), opening.c_str(), ramp.c_str());
  ROS_INFO("planner: %s by default, states %g..%g step %g, velocities %g..%g step %g x %zu finger distances, delta %g; "
           "mu %g xi %g until %s publishes",
           config.method.c_str(), config.mdp.states.min, config.mdp.states.max, config.mdp.states.step, v.min(), v.max(),
           v.step(), config.mdp.finger_distances.size(), config.mdp.tolerance, friction.mu, friction.xi,
           friction_sub_.getTopic().c_str());
}

bool PlannerRos::onPlan(PlanPivot::Request& req, PlanPivot::Response& res) {
  const std::size_t built = planner_->graspsBuilt();
  const PlanAnswer a = planner_->plan(toPlanRequest(req));
  if (planner_->graspsBuilt() != built)
    ROS_INFO("planner: planning for the grasp r %g m, d0 %g m (requested; 0 = configured) from now on", req.grasp_radius,
             req.grasp_d0);
  copyPlannedAction(a, res);
  res.predicted_angle = a.predicted_angle;
  res.held_at_stop = a.held_at_stop;
  res.mu = planner_->friction().mu;
  res.xi = planner_->friction().xi;
  if (!a.success) ROS_WARN("planner: %.4f -> %.4f rad: %s", req.current_angle, req.target_angle, a.message.c_str());
  PlanAnswered planned;
  planned.header.stamp = ros::Time::now();
  planned.current_angle = req.current_angle;
  planned.target_angle = req.target_angle;
  planned.tolerance = req.tolerance > 0.0 ? req.tolerance : tolerance_;
  planned.success = res.success;
  planned.initial_velocity = res.initial_velocity;
  planned.finger_distance = res.finger_distance;
  planned.predicted_angle = res.predicted_angle;
  planned.predicted_stop_time = res.predicted_stop_time;
  planned.steps_to_goal = res.steps_to_goal;
  planned.success_probability = res.success_probability;
  planned_pub_.publish(planned);
  return true;  // a refused request is still an answered one: success = false carries the reason
}

bool PlannerRos::onEnvelope(GetVelocityEnvelope::Request& req, GetVelocityEnvelope::Response& res) {
  try {
    const VelocityEnvelope envelope = planner_->envelope(req.grasp_radius);
    res.envelope = envelopeToMsg(envelope, req.grasp_radius > 0.0 ? req.grasp_radius : configured_radius_);
    res.success = true;
    res.message = envelope.empty() ? "no velocity envelope (envelope/enabled is false): the velocity grid alone"
                                   : "the velocity envelope over " + std::to_string(envelope.angles().size()) +
                                         " tool angles for the grasp r " + formatNumber(res.envelope.radius) + " m";
  } catch (const std::invalid_argument& e) {
    res.success = false;
    res.message = std::string("no velocity envelope for that grasp: ") + e.what();
    ROS_WARN("planner: %s", res.message.c_str());
  }
  return true;
}

void PlannerRos::onFriction(const FrictionEstimate::ConstPtr& msg) {
  try {
    const auto f = FrictionParameters<double>::withStaticOrXi(msg->mu, msg->xi, static_friction_);
    planner_->setFriction(f);
    // Stage 1's slip in the closed grip only from an identified xi (PivotPlanner::setRampSlip).
    planner_->setRampSlip(msg->identified);
    // A guess's first steps stay measurable with no viscous friction (PivotPlanner::setCoulombBound).
    planner_->setCoulombBound(!msg->identified, msg->xi_coulomb_only);
    ROS_INFO("planner: friction estimate mu %g xi %g (%u observations, %s): used from the next plan%s%s", msg->mu, msg->xi,
             msg->observations_used, msg->identified ? "identified" : "not identified",
             planner_->rampSlip() ? ", with stage 1's ramp slip" : "",
             planner_->configured().coulombBound() ? (", its first step inside the state grid with no viscous friction at xi " + formatNumber(msg->xi_coulomb_only)).c_str() : "");
  } catch (const std::invalid_argument& e) {
    ROS_WARN("planner: ignoring friction estimate (%s); keeping mu %g xi %g", e.what(), planner_->friction().mu,
             planner_->friction().xi);
  }
}

}  // namespace baxter_pivoting
