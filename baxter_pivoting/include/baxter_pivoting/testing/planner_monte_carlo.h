// The planner's predictions against Monte Carlo draws of its own noise model, shared by the
// planner-solver gtest and bench_planner_noise (a testing helper, like tag_scene.h): per action
// class, the one-step action and the measured rates of landing within delta and of losing the tool.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "baxter_pivoting/planner/pivot_mdp.h"
#include "baxter_pivoting/planner/pivot_planner.h"

namespace baxter_pivoting {
namespace testing {

/// Of the actions at finger distance `d`, the one whose noise-free pivot from `start` ends closest
/// to the goal's target (velocity 0 when none has that distance).
inline PivotCommand closestActionAt(const PivotMdp& mdp, double start, const GoalRegion& goal, double d) {
  PivotCommand best{0.0, d};
  double best_error = 1e9;
  for (std::size_t k = 0; k < mdp.actions().size(); ++k) {
    const PivotCommand a = mdp.actions()[k];
    if (a.finger_distance != d) continue;
    const double e = std::abs(mdp.evaluate(start, a).final_angle - goal.target);
    if (e < best_error) {
      best_error = e;
      best = a;
    }
  }
  return best;
}

/// How many of `draws` pivots of `a` from `start`, each with a velocity factor max(0, 1 + velocity_sigma z)
/// and a finger distance d + finger_sigma z (z standard normal, in that order), lose the tool
/// (d >= d0) and how many end within `goal`, through the dynamics core.
struct MonteCarloCounts {
  int within = 0;
  int lost = 0;
};
inline MonteCarloCounts monteCarloCounts(const PivotMdp& mdp, double start, const PivotCommand& a,
                                         const GoalRegion& goal, double velocity_sigma, double finger_sigma,
                                         int draws, std::mt19937_64& rng, std::normal_distribution<double>& z) {
  MonteCarloCounts n;
  for (int i = 0; i < draws; ++i) {
    const double alpha = std::max(0.0, 1.0 + velocity_sigma * z(rng));
    const double d = a.finger_distance + finger_sigma * z(rng);
    if (d >= mdp.model().tool.d0) {
      ++n.lost;
      continue;
    }
    if (d <= 0.0) continue;
    const Transition t = mdp.evaluate(start, {a.velocity * alpha, d});
    if (!t.failed() && goal.contains(t.final_angle)) ++n.within;
  }
  return n;
}

/// One action class: the planner's predictions for `action` and what `draws` Monte Carlo pivots did.
struct ActionClassRates {
  PivotCommand action;
  double predicted = 0.0;       ///< successProbability, one step
  double predicted_loss = 0.0;  ///< NoiseModel::contactLoss
  MonteCarloCounts counts;
};

/// For each finger distance of `config`'s grid, the one-step action from theta0 = 0 closest to the
/// goal (closestActionAt), its predicted rates and monteCarloCounts with the config's noise model,
/// all drawn from one generator seeded with `seed`.
inline std::vector<ActionClassRates> oneStepRatesPerFingerDistance(const PlannerConfig& config,
                                                                   const PivotModel<double>& model,
                                                                   const GoalRegion& goal, int draws,
                                                                   std::uint64_t seed) {
  const PivotMdp mdp(config.mdp, model);
  const TransitionTable table(mdp);
  const NoiseModel noise(config.noise);
  const StepsToGoal steps = solveShortestPath(table, goal);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<ActionClassRates> out;
  for (const double d : config.mdp.finger_distances) {
    ActionClassRates r;
    r.action = closestActionAt(mdp, 0.0, goal, d);
    r.predicted = successProbability(mdp, 0.0, r.action, goal, 1, steps, noise);
    r.predicted_loss = noise.contactLoss(model.tool.d0 - d);
    r.counts = monteCarloCounts(mdp, 0.0, r.action, goal, config.noise.velocity_sigma, config.noise.finger_sigma,
                                draws, rng, z);
    out.push_back(r);
  }
  return out;
}

}  // namespace testing
}  // namespace baxter_pivoting
