// Executing one attempt of Algorithm 1 on a robot, without ROS: the stage-1 motion that gives the
// tool the planned initial angular velocity (Eq. 7), the timing of the finger opening against the
// arm's stop (paper Sec. IV-A.1) and of the re-grip at the predicted stop (Sec. IV-A.3), the
// gripper's metres <-> Baxter-percent mapping, goal validation and the per-attempt bookkeeping.
//
// The executor node only translates: joint states and tf in, these numbers out as joint and
// gripper commands.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"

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

/// What stage 1 drives: the pivot point's velocity in the pivot frame's x-y plane (m/s) and the
/// gripper's rotation rate about the pivot axis (rad/s). Stopping instantly from it leaves the tool
/// turning at the planned theta_dot_0 relative to the gripper (Eq. 7 generalised).
struct PivotPointVelocity {
  double v_x = 0.0;
  double v_y = 0.0;
  double omega_z = 0.0;
  /// Largest linear speed of the pivot point, m/s.
  double linearSpeed() const;
};

/// The stage-1 velocity for `theta_dot0` (rad/s) with the tool at `theta` (rad) and its centre of
/// mass at `radius` (m): a fraction `rotation_fraction` in [0, 1] of theta_dot0 comes from turning
/// the gripper about the pivot axis, the rest from translating the pivot point along r_perp.
/// Throws std::invalid_argument on bad input.
PivotPointVelocity stage1Velocity(double theta_dot0, double theta, double radius, double rotation_fraction);

/// Stage 1 in time: ramp the commanded twist from zero to the full velocity at bounded
/// acceleration, hold it for `cruise_time` so the arm tracks it, then stage 2 stops the arm.
struct Stage1Profile {
  double ramp_time = 0.0;    ///< s from rest to the full velocity
  double cruise_time = 0.0;  ///< s at the full velocity before the stop command

  /// Fraction in [0, 1] of the full velocity to command `t` seconds after the start (smooth
  /// cosine ramp, so the arm's acceleration starts and ends at zero).
  double scaleAt(double t) const;
  /// The integral of scaleAt from the start to `t`: s at full speed travelled by then.
  double travelAt(double t) const;
  /// The largest rate of scaleAt (1/s), at mid-ramp; 0 without a ramp.
  double peakScaleRate() const;
  /// The time on the ramp at which scaleAt reaches `scale` in [0, 1] (its inverse there).
  double timeAtScale(double scale) const;
  /// s after the start at which the stop command is sent.
  double stopTime() const { return ramp_time + cruise_time; }
  /// Distance the pivot point travels before the stop command, for a full speed `speed` (m/s).
  double distance(double speed) const { return speed * (0.5 * ramp_time + cruise_time); }
};

/// The profile reaching `velocity` with linear acceleration at most `max_linear_acceleration`
/// (m/s^2) and angular acceleration at most `max_angular_acceleration` (rad/s^2); the cosine ramp's
/// peak acceleration is pi/2 times its mean. Throws std::invalid_argument on bad input.
Stage1Profile makeStage1Profile(const PivotPointVelocity& velocity, double max_linear_acceleration,
                                double max_angular_acceleration, double cruise_time);

/// A smooth joint-space move (all joints along the straight line, arriving together) for the return
/// to the start pose and the reach: commanding the robot's position mode with a far target lets its
/// controller accelerate as hard as it can, which would make the loosely held tool slip; a
/// trajectory of near targets bounds the acceleration the tool feels. Its profile is the quicker
/// of two with the same limits: one cosine over the whole move (short moves), or cosine ramps of
/// the acceleration up to the slowest joint's velocity limit, a cruise at it, and down again (long
/// moves: the cosine alone averages 2/pi of its peak velocity). Either starts and ends at rest with
/// zero acceleration.
class JointMove {
 public:
  /// From `from` to `to` (rad), no joint faster than `max_velocity` (rad/s) or accelerating more than
  /// `max_acceleration` (rad/s^2). Throws std::invalid_argument on bad input.
  JointMove(std::vector<double> from, std::vector<double> to, double max_velocity, double max_acceleration);
  /// The same with a velocity limit per joint (`max_velocities`, one per joint: the wrist's motors
  /// are faster than the shoulder's).
  JointMove(std::vector<double> from, std::vector<double> to, const std::vector<double>& max_velocities,
            double max_acceleration);
  double duration() const { return duration_; }
  /// Joint positions `t` seconds after the start (the target after the duration).
  std::vector<double> at(double t) const;
  /// Joint velocities at `t` (zero outside the move).
  std::vector<double> velocityAt(double t) const;

 private:
  /// Fraction of the way (0 .. 1) at `t`, and its rate (1/s).
  double progress(double t) const;
  double rate(double t) const;

  std::vector<double> from_, to_;
  double duration_ = 0.0;
  double ramp_ = 0.0;    ///< s of each ramp of the cruising profile; 0: one cosine over the duration
  double cruise_ = 0.0;  ///< 1/s, the cruising profile's rate
};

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

/// In-plane gravity for the planner and the estimator (paper Eq. 5, generalised direction) from the
/// gravity vector in the pivot frame (m/s^2; its z component, along the pivot axis, exerts no
/// torque). Below `horizontal_threshold` (m/s^2) the plane counts as horizontal, so a gripper
/// levelled to within calibration error uses the exact horizontal-plane model.
/// InPlaneGravity::fromPivotFrame with that threshold applied.
InPlaneGravity planeGravityFromPivotFrame(double g_x, double g_y, double horizontal_threshold);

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

/// One attempt, for the action's result, the CSV and the plots.
struct AttemptEntry {
  unsigned attempt = 0;
  double target_angle = 0.0;
  double tolerance = 0.0;
  double start_angle = 0.0;
  double initial_velocity = 0.0;  ///< rad/s commanded
  double finger_distance = 0.0;   ///< m commanded
  double gravity = 0.0;           ///< m/s^2, in-plane g_p
  double predicted_angle = 0.0;
  double observed_angle = 0.0;
  double mu = 0.0;  ///< estimate after this attempt's update
  double xi = 0.0;
  bool reached = false;
};

/// The attempts of one goal, and their CSV form (one header, one line per attempt; the goal's
/// label in the first column so several goals can share a file).
class AttemptLog {
 public:
  explicit AttemptLog(std::string goal_label) : label_(std::move(goal_label)) {}
  void add(const AttemptEntry& entry) { entries_.push_back(entry); }
  const std::vector<AttemptEntry>& entries() const { return entries_; }
  const std::string& label() const { return label_; }

  static std::string csvHeader();
  std::string csvLines() const;
  /// Appends the lines to `path`, writing the header first when the file is new or empty.
  /// Returns false (and leaves `error`) when the file cannot be written.
  bool appendCsv(const std::string& path, std::string* error) const;

 private:
  std::string label_;
  std::vector<AttemptEntry> entries_;
};

}  // namespace baxter_pivoting
