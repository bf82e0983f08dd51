// Goal checks: the defaults filled in, or a reason to reject the goal.
#include "baxter_pivoting/execution/pivot_goal.h"

#include <cmath>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

std::string clipEchoed(const std::string& text, size_t max_chars) {
  if (text.size() <= max_chars) return text;
  return text.substr(0, max_chars) + "... (" + formatNumber(text.size()) + " characters)";
}

ResolvedGoal resolveGoal(const PivotGoalRequest& goal, const PivotGoalLimits& limits, double default_tolerance,
                         unsigned default_max_attempts) {
  ResolvedGoal out;
  auto reject = [&out](const std::string& why) {
    out.valid = false;
    out.reason = why;
    return out;
  };
  if (!std::isfinite(goal.target_angle)) return reject("target_angle must be finite (got " + formatNumber(goal.target_angle) + ")");
  if (goal.target_angle < limits.min_target || goal.target_angle > limits.max_target)
    return reject("target_angle " + formatNumber(goal.target_angle) + " rad is outside [" + formatNumber(limits.min_target) + ", " +
                  formatNumber(limits.max_target) + "]");
  if (!std::isfinite(goal.tolerance)) return reject("tolerance must be finite (got " + formatNumber(goal.tolerance) + ")");
  if (goal.tolerance < 0.0) return reject("tolerance must be >= 0 (got " + formatNumber(goal.tolerance) + "; 0 = default)");
  if (goal.tolerance > limits.max_tolerance)
    return reject("tolerance " + formatNumber(goal.tolerance) + " rad exceeds the limit " + formatNumber(limits.max_tolerance));
  if (goal.max_attempts > limits.max_attempts)
    return reject("max_attempts " + formatNumber(goal.max_attempts) + " exceeds the limit " +
                  formatNumber(limits.max_attempts));
  const std::string side = goal.side.empty() ? limits.configured_side : goal.side;
  if (side != "left" && side != "right")
    return reject("side must be \"left\", \"right\" or empty (got \"" + clipEchoed(side) + "\")");
  if (side != limits.configured_side)
    return reject("side \"" + side + "\" is not the arm this executor was started for (\"" + limits.configured_side +
                  "\": the tool, camera and frames are configured for it)");
  out.valid = true;
  out.target_angle = goal.target_angle;
  out.tolerance = goal.tolerance > 0.0 ? goal.tolerance : default_tolerance;
  out.max_attempts = goal.max_attempts > 0 ? goal.max_attempts : default_max_attempts;
  out.side = side;
  return out;
}

}  // namespace baxter_pivoting
