// The in-plane gravity the planner and the estimator use, from gravity measured in the pivot frame.
#pragma once

#include "baxter_pivoting/dynamics/pivot_dynamics.h"

namespace baxter_pivoting {

/// In-plane gravity for the planner and the estimator (paper Eq. 5, generalised direction) from the
/// gravity vector in the pivot frame (m/s^2; its z component, along the pivot axis, exerts no
/// torque). Below `horizontal_threshold` (m/s^2) the plane counts as horizontal, so a gripper
/// levelled to within calibration error uses the exact horizontal-plane model.
/// InPlaneGravity::fromPivotFrame with that threshold applied.
InPlaneGravity planeGravityFromPivotFrame(double g_x, double g_y, double horizontal_threshold);

}  // namespace baxter_pivoting
