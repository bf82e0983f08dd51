// The planner node's wrapper (see planner_ros.h).
#include "planner_ros.h"

#include <algorithm>
#include <cmath>

#include "baxter_pivoting/ros/envelope_params.h"
#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {

namespace {
GridSpec loadGrid(const ros::NodeHandle& pnh, const std::string& name) {
  return {requireParam<double>(pnh, name + "/min"), requireParam<double>(pnh, name + "/max"),
          requireParam<double>(pnh, name + "/step")};
}
}  // namespace

PlannerConfig PlannerRos::loadConfig(const ros::NodeHandle& pnh) {
  PlannerConfig c;
  c.method = requireParam<std::string>(pnh, "method");
  c.mdp.states = loadGrid(pnh, "states");
  c.mdp.velocities = loadGrid(pnh, "velocities");
  c.mdp.finger_distances = requireParam<std::vector<double>>(pnh, "finger_distances");
  c.mdp.tolerance = requireParam<double>(pnh, "tolerance");
  c.mdp.integration.max_step = requireParam<double>(pnh, "integration/max_step");
  c.mdp.integration.relative_step = requireParam<double>(pnh, "integration/relative_step");
  c.mdp.integration.max_time = requireParam<double>(pnh, "integration/max_time");
  c.q_learning.alpha = requireParam<double>(pnh, "q_learning/alpha");
  c.q_learning.gamma = requireParam<double>(pnh, "q_learning/gamma");
  c.q_learning.epsilon = requireParam<double>(pnh, "q_learning/epsilon");
  c.q_learning.epsilon_decay = requireParam<double>(pnh, "q_learning/epsilon_decay");
  c.q_learning.iterations_per_episode = requireParam<int>(pnh, "q_learning/iterations_per_episode");
  c.q_learning.max_episodes = requireParam<int>(pnh, "q_learning/max_episodes");
  c.q_learning.initial_value = requireParam<double>(pnh, "q_learning/initial_value");
  const int seed = requireParam<int>(pnh, "q_learning/seed");
  if (seed < 0) throw ParameterError("parameter " + pnh.resolveName("q_learning/seed") + " must be >= 0");
  c.q_learning.seed = static_cast<std::uint64_t>(seed);
  c.noise.velocity_sigma = requireParam<double>(pnh, "noise/velocity_sigma");
  c.noise.finger_sigma = requireParam<double>(pnh, "noise/finger_sigma");
  c.noise.samples = requireParam<int>(pnh, "noise/samples");
  c.noise.max_contact_loss = requireParam<double>(pnh, "noise/max_contact_loss");
  c.noise.max_probe_contact_loss = requireParam<double>(pnh, "noise/max_probe_contact_loss");
  c.gravity.g_p = requireParam<double>(pnh, "gravity/g_p");
  c.gravity.direction = requireParam<double>(pnh, "gravity/direction");
  const int cached = optionalParam<int>(pnh, "max_cached_models", 8);
  if (cached < 1) throw ParameterError("parameter " + pnh.resolveName("max_cached_models") + " must be >= 1");
  c.max_cached_models = static_cast<std::size_t>(cached);
  return c;
}

VelocityEnvelope PlannerRos::loadEnvelope(const ros::NodeHandle& nh) {
  if (!envelopeEnabled(nh)) return VelocityEnvelope();
  const std::string side = requireParam<std::string>(nh, "side");
  const std::vector<double> start = requireParam<std::vector<double>>(nh, "executor/start_pose/" + side);
  const VelocityEnvelope envelope = loadVelocityEnvelope(nh, start);
  ROS_INFO("planner: velocity envelope over %zu tool angles: theta_dot_0 at most %.2f..%.2f rad/s towards larger, "
           "%.2f..%.2f towards smaller angles",
           envelope.angles().size(), envelope.minimum(1.0),
           *std::max_element(envelope.maxPositive().begin(), envelope.maxPositive().end()), envelope.minimum(-1.0),
           *std::max_element(envelope.maxNegative().begin(), envelope.maxNegative().end()));
  return envelope;
}

PlannerRos::PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh) {
  const ToolParameters tool = loadToolParameters(nh);
  const FrictionParameters<double> friction = loadFriction(nh, "initial_friction");
  static_friction_ = optionalParam<double>(nh, "tool/static_friction", 0.0);
  PlannerConfig config = loadConfig(pnh);
  config.mdp.envelope = loadEnvelope(nh);
  try {
    planner_ = std::make_unique<PivotPlanner>(config, tool, friction);
  } catch (const std::invalid_argument& e) {
    // The core names the setting by its key under the node's namespace.
    throw ParameterError("invalid parameter under " + pnh.getNamespace() + ": " + e.what());
  }
  service_ = nh.advertiseService("plan", &PlannerRos::onPlan, this);
  friction_sub_ = nh.subscribe("friction", 1, &PlannerRos::onFriction, this);
  const UniformGrid v(config.mdp.velocities, "velocities");
  ROS_INFO("planner: %s by default, states %g..%g step %g, velocities %g..%g step %g x %zu finger distances, delta %g; "
           "mu %g xi %g until %s publishes",
           config.method.c_str(), config.mdp.states.min, config.mdp.states.max, config.mdp.states.step, v.min(), v.max(),
           v.step(), config.mdp.finger_distances.size(), config.mdp.tolerance, friction.mu, friction.xi,
           friction_sub_.getTopic().c_str());
}

bool PlannerRos::onPlan(PlanPivot::Request& req, PlanPivot::Response& res) {
  PlanRequest r;
  r.current_angle = req.current_angle;
  r.target_angle = req.target_angle;
  r.tolerance = req.tolerance;
  r.gravity = req.gravity;
  r.gravity_direction = req.gravity_direction;
  r.method = req.method;
  r.explore_away_from = req.explore_away_from;
  const PlanAnswer a = planner_->plan(r);
  res.success = a.success;
  res.message = a.message;
  res.initial_velocity = a.initial_velocity;
  res.finger_distance = a.finger_distance;
  res.predicted_angle = a.predicted_angle;
  res.predicted_stop_time = a.predicted_stop_time;
  res.held_at_stop = a.held_at_stop;
  res.steps_to_goal = a.steps_to_goal;
  res.success_probability = a.success_probability;
  res.mu = planner_->friction().mu;
  res.xi = planner_->friction().xi;
  if (!a.success) ROS_WARN("planner: %.4f -> %.4f rad: %s", req.current_angle, req.target_angle, a.message.c_str());
  return true;  // a refused request is still an answered one: success = false carries the reason
}

void PlannerRos::onFriction(const FrictionEstimate::ConstPtr& msg) {
  try {
    const auto f = FrictionParameters<double>::make(msg->mu, msg->xi, static_friction_ > 0.0 ? static_friction_ : msg->xi);
    planner_->setFriction(f);
    ROS_INFO("planner: friction estimate mu %g xi %g (%u observations): used from the next plan", msg->mu, msg->xi,
             msg->observations_used);
  } catch (const std::invalid_argument& e) {
    ROS_WARN("planner: ignoring friction estimate (%s); keeping mu %g xi %g", e.what(), planner_->friction().mu,
             planner_->friction().xi);
  }
}

}  // namespace baxter_pivoting
