// Stage 1 of a pivot in the pivot frame, without ROS: the velocity that gives the tool the planned
// initial angular velocity (Eq. 7), and its profile in time (a cosine ramp, then a cruise until the
// stop command).
#pragma once

namespace baxter_pivoting {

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

}  // namespace baxter_pivoting
