// A pivot goal as the executor's action receives it, without ROS: its limits, its defaults, the
// reason to reject it, and the clipped echo of a client's text in that reason.
#pragma once

#include <cstddef>
#include <string>

namespace baxter_pivoting {

/// `text` as a message may quote it: at most `max_chars` characters of it, then "... (N characters)",
/// so that a 10 kB string sent by a client or another node is not echoed whole.
std::string clipEchoed(const std::string& text, size_t max_chars = 40);

/// A goal as the action receives it, checked before it is accepted.
struct PivotGoalRequest {
  double target_angle = 0.0;  ///< rad
  double tolerance = 0.0;     ///< rad, 0 = default
  unsigned max_attempts = 0;  ///< 0 = default
  std::string side;           ///< "left" | "right" | "" (configured)
};

/// Limits a goal must respect.
struct PivotGoalLimits {
  double min_target = -1.5;  ///< rad
  double max_target = 1.5;   ///< rad
  double max_tolerance = 0.5;  ///< rad
  unsigned max_attempts = 20;
  std::string configured_side = "left";  ///< the side the nodes were started for
};

/// The goal with its defaults filled in, or a reason to reject it.
struct ResolvedGoal {
  bool valid = false;
  std::string reason;  ///< why it is rejected (empty when valid)
  double target_angle = 0.0;
  double tolerance = 0.0;
  unsigned max_attempts = 0;
  std::string side;
};
ResolvedGoal resolveGoal(const PivotGoalRequest& goal, const PivotGoalLimits& limits, double default_tolerance,
                         unsigned default_max_attempts);

}  // namespace baxter_pivoting
