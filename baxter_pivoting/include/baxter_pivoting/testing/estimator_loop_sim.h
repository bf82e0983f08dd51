// Test and bench support: a simulated Algorithm 1 loop (plan -> execute -> observe -> refit) for
// the friction estimator, ROS-free and header-only.
//
// The action choice here STANDS IN for the planner's one-step choice (the real planner lives in
// its own area): an exhaustive search over the paper's action grid (§V: finger distances
// {0.0171 ... 0.0187} m, 75 velocities 0.28 ... 21.0 rad/s) for the action whose predicted final
// angle under the current estimate is closest to the goal. The "true world" is the dynamics core
// with the true friction, plus Gaussian noise on every measured angle.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "baxter_pivoting/estimator/friction_estimator.h"
#include "baxter_pivoting/dynamics/pivot_dynamics.h"

namespace baxter_pivoting {
namespace estimator_sim {

struct GridAction {
  double velocity = 0.0;  ///< rad/s
  double distance = 0.0;  ///< m
};

/// The paper's action grid for the 0.79 rad experiments (§V): 5 finger distances x 75 velocities.
inline std::vector<GridAction> paperActionGrid() {
  std::vector<GridAction> grid;
  for (double d : {0.0171, 0.0175, 0.0179, 0.0183, 0.0187})
    for (int k = 1; k <= 75; ++k) grid.push_back({0.28 * k, d});
  return grid;
}

/// The grid of the paper's 0.52 rad experiment (§V): 5 finger distances x 0.2 ... 15 rad/s in
/// steps of 0.2. From theta0 = 0 it cannot reach 0.79 rad in one attempt.
inline std::vector<GridAction> paperActionGrid15() {
  std::vector<GridAction> grid;
  for (double d : {0.0171, 0.0175, 0.0179, 0.0183, 0.0187})
    for (int k = 1; k <= 75; ++k) grid.push_back({0.2 * k, d});
  return grid;
}

inline PivotModel<double> modelWith(const ToolParameters& tool, double mu, double xi,
                                    const InPlaneGravity& gravity = {}) {
  PivotModel<double> m;
  m.tool = tool;
  m.friction = FrictionParameters<double>::make(mu, xi);
  m.gravity = gravity;
  return m;
}

/// The grid action whose predicted final angle from `theta` (under mu, xi) is closest to `goal`.
inline GridAction bestOneStepAction(const ToolParameters& tool, double mu, double xi, double theta, double goal,
                                    const std::vector<GridAction>& grid = paperActionGrid()) {
  const auto model = modelWith(tool, mu, xi);
  GridAction best = grid.front();
  double best_error = INFINITY;
  for (const auto& a : grid) {
    const double error = std::abs(simulate(model, theta, a.velocity, a.distance).final_angle - goal);
    if (error < best_error) {
      best_error = error;
      best = a;
    }
  }
  return best;
}

/// The true world: the pivot's final angle under the true friction (noise-free).
inline double trueFinalAngle(const ToolParameters& tool, double mu, double xi, double theta, const GridAction& a) {
  return simulate(modelWith(tool, mu, xi), theta, a.velocity, a.distance).final_angle;
}

struct LoopSettings {
  double true_mu = 0.00568, true_xi = 11.976;  ///< the paper's pre-estimated values
  double start_angle = 0.0, goal = 0.79, tolerance = 0.1;  ///< rad (tolerance = the paper's delta)
  double angle_noise = 0.02;  ///< rad, standard deviation of every measured angle
  int max_attempts = 30;
  /// false: Algorithm 1 proper, each attempt starts where the last one ended (the tool is put
  /// back at start_angle only when it overshot the goal, since pivots only turn it forward);
  /// true: every attempt starts from start_angle (the paper's repeated trials from theta0 = 0).
  bool restart_each_attempt = false;
  bool stop_at_goal = true;
  std::vector<GridAction> grid = paperActionGrid();  ///< the actions the stand-in planner picks from
};

struct LoopResult {
  int attempts = 0;       ///< attempts executed
  bool reached = false;   ///< the last attempt ended within tolerance of the goal (true angle)
  std::vector<double> true_angles;  ///< true final angle of every attempt
};

/// Runs the loop on `estimator` (which keeps its observations afterwards).
inline LoopResult runAlgorithm1(FrictionEstimator& estimator, const LoopSettings& s, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, s.angle_noise);
  const ToolParameters& tool = estimator.config().tool;
  LoopResult result;
  double true_theta = s.start_angle;
  double measured_theta = true_theta + noise(rng);
  for (int attempt = 0; attempt < s.max_attempts; ++attempt) {
    if (s.restart_each_attempt || measured_theta > s.goal + s.tolerance) {
      true_theta = s.start_angle;
      measured_theta = true_theta + noise(rng);
    }
    const auto& est = estimator.estimate();
    const GridAction a = bestOneStepAction(tool, est.mu, est.xi, measured_theta, s.goal, s.grid);
    const double true_final = trueFinalAngle(tool, s.true_mu, s.true_xi, true_theta, a);
    FrictionObservation obs;
    obs.start_angle = measured_theta;
    obs.initial_velocity = a.velocity;
    obs.finger_distance = a.distance;
    obs.observed_angle = true_final + noise(rng);
    estimator.add(obs);
    ++result.attempts;
    result.true_angles.push_back(true_final);
    true_theta = true_final;
    measured_theta = obs.observed_angle;
    result.reached = std::abs(true_final - s.goal) <= s.tolerance;
    if (result.reached && s.stop_at_goal) break;
  }
  return result;
}

}  // namespace estimator_sim
}  // namespace baxter_pivoting
