// A smooth joint-space move without ROS: the return to the start pose and a reach's approach.
#pragma once

#include <vector>

namespace baxter_pivoting {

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

}  // namespace baxter_pivoting
