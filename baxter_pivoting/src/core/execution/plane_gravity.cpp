// In-plane gravity from the pivot frame, a nearly level gripper taken as level.
#include "baxter_pivoting/execution/plane_gravity.h"

#include <cmath>
#include <string>

#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {

namespace {
using validation::requireNonNegative;
void requireFiniteValue(double x, const std::string& name) { validation::requireFinite(x, name); }
}  // namespace

InPlaneGravity planeGravityFromPivotFrame(double g_x, double g_y, double horizontal_threshold) {
  requireFiniteValue(g_x, "gravity x in the pivot frame");
  requireFiniteValue(g_y, "gravity y in the pivot frame");
  requireNonNegative(horizontal_threshold, "horizontal threshold");
  if (std::hypot(g_x, g_y) <= horizontal_threshold) return {};
  return InPlaneGravity::fromPivotFrame(g_x, g_y);
}

}  // namespace baxter_pivoting
