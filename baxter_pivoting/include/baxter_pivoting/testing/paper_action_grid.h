// Test and bench support for the friction estimator, ROS-free and header-only: the paper's action
// grids (§V: finger distances {0.0171 ... 0.0187} m, 75 velocities 0.28 ... 21.0 rad/s), a
// one-step choice over them that stands in for the planner (the action whose predicted final angle
// under an estimate is closest to a goal), and the true world's landing (the dynamics core with the
// true friction). Algorithm 1's loop itself is the core's PivotSession
// (test/core/execution/test_pivot_session_sim.cpp runs it against the core SimWorld).
#pragma once

#include <cmath>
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

}  // namespace estimator_sim
}  // namespace baxter_pivoting
