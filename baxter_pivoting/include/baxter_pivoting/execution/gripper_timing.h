// The gripper's commands in time, without ROS: the finger opening against the arm's stop (stage 2,
// paper Sec. IV-A.1) and the re-grip at the predicted stop (stage 3, Sec. IV-A.3).
#pragma once

namespace baxter_pivoting {

/// The gripper's timing: a fixed latency from command to motion, then a constant finger speed.
struct GripperTiming {
  double latency = 0.05;  ///< s, command to first motion
  double speed = 0.1;     ///< m/s, of the finger separation
  void validate() const;
  /// s from the command until the separation goes from `from` to `to` (m).
  double travelTime(double from, double to) const;
};

/// When to send the stage-2 gripper command relative to the arm's stop command (s; negative means
/// before it) so that the fingers reach `target_distance` `sync_offset` seconds after the stop
/// command. sync_offset = 0: the fingers are at d* the moment the arm starts its abrupt stop, so the
/// whole deceleration is transferred to the tool (the instantaneous stop Eq. 7 assumes).
double releaseCommandTime(const GripperTiming& gripper, double current_distance, double target_distance,
                          double sync_offset);

/// When to send the stage-3 closing command, relative to the arm's stop command (s), so that the
/// fingers close on the tool at its predicted stop: `arm_stop_duration` (s) until the tool turns
/// freely, then `predicted_stop_time` (s, from the planner), minus the fingers' travel.
double regripCommandTime(const GripperTiming& gripper, double release_distance, double grip_distance,
                         double arm_stop_duration, double predicted_stop_time);

}  // namespace baxter_pivoting
