// The planner's loader: one line per key, in config/planner.yaml's order (the yaml holds the
// meaning and the default; nothing here repeats them). Ranges the core does not check are here.
#include "planner_settings.h"

#include <cstdint>
#include <string>
#include <vector>

namespace baxter_pivoting {

namespace {
GridSpec loadGrid(ParamReader& p, const std::string& name) {
  return {p.require<double>(name + "/min"), p.require<double>(name + "/max"), p.require<double>(name + "/step")};
}
}  // namespace

PlannerConfig loadPlannerConfig(ParamReader& p) {
  PlannerConfig c;
  c.method = p.require<std::string>("method");
  c.mdp.states = loadGrid(p, "states");
  c.mdp.velocities = loadGrid(p, "velocities");
  c.mdp.finger_distances = p.require<std::vector<double>>("finger_distances");
  c.mdp.tolerance = p.require<double>("tolerance");
  c.mdp.integration.max_step = p.require<double>("integration/max_step");
  c.mdp.integration.relative_step = p.require<double>("integration/relative_step");
  c.mdp.integration.max_time = p.require<double>("integration/max_time");
  c.q_learning.alpha = p.require<double>("q_learning/alpha");
  c.q_learning.gamma = p.require<double>("q_learning/gamma");
  c.q_learning.epsilon = p.require<double>("q_learning/epsilon");
  c.q_learning.epsilon_decay = p.require<double>("q_learning/epsilon_decay");
  c.q_learning.iterations_per_episode = p.require<int>("q_learning/iterations_per_episode");
  c.q_learning.max_episodes = p.require<int>("q_learning/max_episodes");
  c.q_learning.initial_value = p.require<double>("q_learning/initial_value");
  c.q_learning.seed = static_cast<std::uint64_t>(p.intInRange("q_learning/seed", 0, 2147483647));
  c.noise.velocity_sigma = p.require<double>("noise/velocity_sigma");
  c.noise.finger_sigma = p.require<double>("noise/finger_sigma");
  c.noise.samples = p.require<int>("noise/samples");
  c.noise.max_contact_loss = p.require<double>("noise/max_contact_loss");
  c.noise.max_probe_contact_loss = p.require<double>("noise/max_probe_contact_loss");
  c.gravity.g_p = p.require<double>("gravity/g_p");
  c.gravity.direction = p.require<double>("gravity/direction");
  // Each cached table is states x actions x finger distances; more than a few dozen is a typo.
  c.max_cached_models = static_cast<std::size_t>(p.intInRange("max_cached_models", 1, 64));
  return c;
}

}  // namespace baxter_pivoting
