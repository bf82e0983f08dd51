// When the gripper's stage-2 and stage-3 commands go out.
#include "baxter_pivoting/execution/gripper_timing.h"

#include <cmath>
#include <string>

#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {

namespace {
using validation::requireNonNegative;
void requireFiniteValue(double x, const std::string& name) { validation::requireFinite(x, name); }
void requirePositiveValue(double x, const std::string& name) { validation::requirePositive(x, name); }
}  // namespace

void GripperTiming::validate() const {
  requireNonNegative(latency, "gripper latency");
  requirePositiveValue(speed, "gripper speed");
}

double GripperTiming::travelTime(double from, double to) const {
  requireFiniteValue(from, "finger distance");
  requireFiniteValue(to, "finger distance");
  return latency + std::abs(to - from) / speed;
}

double releaseCommandTime(const GripperTiming& gripper, double current_distance, double target_distance,
                          double sync_offset) {
  gripper.validate();
  requireFiniteValue(sync_offset, "release sync offset");
  return sync_offset - gripper.travelTime(current_distance, target_distance);
}

double regripCommandTime(const GripperTiming& gripper, double release_distance, double grip_distance,
                         double arm_stop_duration, double predicted_stop_time) {
  gripper.validate();
  requireNonNegative(arm_stop_duration, "arm stop duration");
  requireNonNegative(predicted_stop_time, "predicted stop time");
  return arm_stop_duration + predicted_stop_time - gripper.travelTime(release_distance, grip_distance);
}

}  // namespace baxter_pivoting
