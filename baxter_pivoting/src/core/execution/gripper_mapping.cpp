// The gripper's metres <-> Baxter-percent mapping.
#include "baxter_pivoting/execution/gripper_mapping.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {

namespace {
using validation::requireNonNegative;
void requireFiniteValue(double x, const std::string& name) { validation::requireFinite(x, name); }
}  // namespace

void GripperMapping::validate() const {
  requireNonNegative(closed_distance, "gripper closed distance");
  requireNonNegative(open_distance, "gripper open distance");
  if (open_distance <= closed_distance)
    throw std::invalid_argument("gripper open distance (" + formatNumber(open_distance) +
                                ") must exceed the closed distance (" + formatNumber(closed_distance) + ")");
}

double GripperMapping::percentFromDistance(double distance) const {
  requireFiniteValue(distance, "finger distance");
  const double p = 100.0 * (distance - closed_distance) / (open_distance - closed_distance);
  return std::clamp(p, 0.0, 100.0);
}

double GripperMapping::distanceFromPercent(double percent) const {
  return closed_distance + percent / 100.0 * (open_distance - closed_distance);
}

}  // namespace baxter_pivoting
