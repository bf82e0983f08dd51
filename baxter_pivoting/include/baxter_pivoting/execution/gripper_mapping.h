// Baxter's electric gripper's position command: percent (0 closed .. 100 open) <-> finger separation (m).
#pragma once

namespace baxter_pivoting {

/// Baxter's electric gripper: position 0 % (closed) .. 100 % (open), linear in finger separation.
struct GripperMapping {
  double closed_distance = 0.016;  ///< m, finger separation at 0 %
  double open_distance = 0.057666;  ///< m, finger separation at 100 %

  /// Throws std::invalid_argument unless both are finite, >= 0 and open > closed.
  void validate() const;
  /// The percent command for a separation, clipped to [0, 100]. Throws on a non-finite distance.
  double percentFromDistance(double distance) const;
  /// The separation a percent position means (not clipped: the caller reads a state).
  double distanceFromPercent(double percent) const;
};

}  // namespace baxter_pivoting
