// Shared set-ups of the planner tests: the paper's tool, friction and grids.
#pragma once

#include "baxter_pivoting/planner/pivot_planner.h"

namespace baxter_pivoting {
namespace testing {

inline PivotModel<double> paperModel(double g_p = 0.0, double direction = 0.0) {
  PivotModel<double> m;
  m.friction = FrictionParameters<double>::make(0.00568, 11.976);
  m.gravity = {g_p, direction};
  return m;
}

/// The paper's first set-up (v_max 15 rad/s, step 0.2) or its second (v_max 21, step 0.28).
inline PlannerConfig paperConfig(double v_max = 15.0) {
  PlannerConfig c;
  c.mdp.velocities = {0.0, v_max, v_max == 15.0 ? 0.2 : v_max / 75.0};
  // The paper's objective: the shortest plan (at its 0.5 mm finger accuracy every grip above
  // 17.7 mm risks the tool more than max_contact_loss, and keeping it would lengthen most plans).
  c.noise.keep_tool_first = false;
  return c;
}

/// The outcome of an action by the dynamics core itself, with its default integration.
inline double simulatedFinalAngle(const PivotModel<double>& m, double theta0, double velocity, double d) {
  return simulate(m, theta0, velocity, d).final_angle;
}

}  // namespace testing
}  // namespace baxter_pivoting
