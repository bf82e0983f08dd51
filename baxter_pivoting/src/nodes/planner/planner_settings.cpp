// The planner's loader: one line per key, in config/planner.yaml's order (the yaml holds the
// meaning and the default; nothing here repeats them). Ranges the core does not check are here.
#include "planner_settings.h"

#include <cstdint>
#include <string>
#include <vector>

namespace baxter_pivoting {

namespace {
GridSpec loadGrid(const ros::NodeHandle& shared, const std::string& name) {
  return {requireParam<double>(shared, name + "/min"), requireParam<double>(shared, name + "/max"),
          requireParam<double>(shared, name + "/step")};
}
}  // namespace

PlannerConfig loadPlannerConfig(const ros::NodeHandle& shared, ParamReader& p) {
  PlannerConfig c;
  // The grip, shared with the executor and the estimator (config/tool.yaml): one finger error and
  // one limit on the risk of losing the tool, for plans and identification probes alike.
  c.noise.finger_sigma = loadFingerSigma(shared);
  c.noise.max_contact_loss = loadMaxContactLoss(shared);
  c.noise.max_probe_contact_loss = c.noise.max_contact_loss;
  c.method = p.require<std::string>("method");
  // The grids are shared with the friction estimator (config/tool.yaml, /pivot/grid).
  c.mdp.states = loadGrid(shared, "grid/states");
  c.mdp.velocities = loadGrid(shared, "grid/velocities");
  c.mdp.finger_distances = p.require<std::vector<double>>("finger_distances");
  c.mdp.tolerance = p.require<double>("tolerance");
  IntegrationOptions& integration = c.mdp.integration;
  QLearningConfig& q = c.q_learning;
  NoiseConfig& noise = c.noise;
  p.requireAll<double>({{"integration/max_step", &integration.max_step},
                        {"integration/relative_step", &integration.relative_step},
                        {"integration/max_time", &integration.max_time},
                        {"q_learning/alpha", &q.alpha},
                        {"q_learning/gamma", &q.gamma},
                        {"q_learning/epsilon", &q.epsilon},
                        {"q_learning/epsilon_decay", &q.epsilon_decay}});
  p.requireAll<int>({{"q_learning/iterations_per_episode", &q.iterations_per_episode},
                     {"q_learning/max_episodes", &q.max_episodes}});
  q.initial_value = p.require<double>("q_learning/initial_value");
  q.seed = static_cast<std::uint64_t>(p.intInRange("q_learning/seed", 0, 2147483647));
  noise.velocity_sigma = p.require<double>("noise/velocity_sigma");
  noise.samples = p.require<int>("noise/samples");
  noise.keep_tool_first = p.require<bool>("noise/keep_tool_first");
  p.requireAll<double>({{"gravity/g_p", &c.gravity.g_p},
                        {"gravity/direction", &c.gravity.direction}});
  // Each cached table is states x actions x finger distances; more than a few dozen is a typo.
  c.max_cached_models = static_cast<std::size_t>(p.intInRange("max_cached_models", 1, 64));
  c.coulomb_bound = p.require<bool>("coulomb_bound");
  c.coulomb_bound_margin = p.inRange("coulomb_bound_margin", 0.0, 10.0);
  return c;
}

}  // namespace baxter_pivoting
