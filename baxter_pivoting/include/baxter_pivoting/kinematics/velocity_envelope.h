// The velocity envelope: the largest initial angular velocity theta_dot_0 (paper Eq. 7) the arm
// delivers from its start pose, per tool angle and pivot direction, within the URDF's joint velocity
// and position limits and the joints' acceleration limits (joint_acceleration_limits.h). ROS-free.
//
// VelocityEnvelope is the table (tool angle -> max |theta_dot_0| towards +theta and towards
// -theta). Plain data, shared by the planner (it plans within it: mdp config `envelope`) and the
// executor (it checks a plan against it with a tolerance, so a plan exactly at the limit passes).
// The table is computed from the kinematics in envelope_computation.h, by the stage-1 law
// (stage1_law.h) and its check on the model (stage1_check.h).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "baxter_pivoting/dynamics/release_model.h"

namespace baxter_pivoting {

/// Relative tolerance of VelocityEnvelope::allows: a plan at the limit, or a rounding error above
/// it, is deliverable.
constexpr double kEnvelopeTolerance = 1e-6;

/// |velocity| <= limit with kEnvelopeTolerance's slack: the one comparison of a planned velocity
/// against a limit (a plan exactly at the limit, or a rounding error above it, passes).
bool withinVelocityLimit(double velocity, double limit, double tolerance = kEnvelopeTolerance);

class VelocityEnvelope {
 public:
  /// Empty: no limit (allows() is always true).
  VelocityEnvelope() = default;
  /// `angles` strictly increasing (rad), `max_positive` / `max_negative` the deliverable
  /// |theta_dot_0| (rad/s, >= 0) towards larger / smaller angles at each. Throws
  /// std::invalid_argument naming the problem.
  VelocityEnvelope(std::vector<double> angles, std::vector<double> max_positive, std::vector<double> max_negative);

  bool empty() const { return angles_.empty(); }
  const std::vector<double>& angles() const { return angles_; }
  const std::vector<double>& maxPositive() const { return max_positive_; }
  const std::vector<double>& maxNegative() const { return max_negative_; }

  /// The deliverable |theta_dot_0| at `theta` in the direction of `direction`'s sign (>= 0: towards
  /// larger angles): between two table angles the smaller of their values (conservative), beyond
  /// the ends the end value. Infinity when empty.
  double limit(double theta, double direction) const;
  /// |velocity| <= limit(theta, velocity) * (1 + tolerance) (+ tolerance absolute).
  bool allows(double theta, double velocity, double tolerance = kEnvelopeTolerance) const;
  /// Multiplies every limit by `factor` in (0, 1] (a margin below what the kinematic model allows:
  /// the arm never starts stage 1 exactly at the pose the table was computed for). Throws
  /// std::invalid_argument outside (0, 1].
  void scaleLimits(double factor);
  /// The smallest limit over the table in one direction (the velocity grid's largest safe value).
  double minimum(double direction) const;

  /// The stage-1 rotation fraction each entry was computed with (one per angle and direction, in
  /// [0, 1]); the executor must drive stage 1 with it for the limit to hold. Throws
  /// std::invalid_argument on wrong sizes or values.
  void setRotationFractions(std::vector<double> positive, std::vector<double> negative);
  bool hasRotationFractions() const { return !fraction_positive_.empty(); }
  /// The fraction of the table angle nearest to `theta` in `direction`'s sign; `fallback` when the
  /// table has none.
  double rotationFraction(double theta, double direction, double fallback) const;

  /// The stage-2 stop's deceleration per angle and direction (rad/s^2 of the Eq.-7-equivalent
  /// velocity, > 0, infinity for an instantaneous stop): theta_dot_0_max over the stop time the
  /// joints' accelerations give at that speed. The joints' velocities scale with theta_dot_0, so
  /// does the stop time, and the deceleration holds at any speed. Throws std::invalid_argument on
  /// wrong sizes or values.
  void setStopDecelerations(std::vector<double> positive, std::vector<double> negative);
  bool hasStopDecelerations() const { return !stop_positive_.empty(); }
  /// The deceleration of the table angle nearest to `theta` in `direction`'s sign; `fallback` when
  /// the table has none.
  double stopDeceleration(double theta, double direction, double fallback) const;

  /// What stage 1's theta_dot_0 is made of at the stop command, per angle and direction (fractions
  /// of theta_dot_0, StopProfile::turn_share / along_share): the gripper's turn and the pivot
  /// point's motion along the tool. Like the deceleration they hold at any speed (the joint
  /// velocities scale with theta_dot_0). Throws std::invalid_argument on wrong sizes or values.
  void setStopShares(std::vector<double> turn_positive, std::vector<double> turn_negative,
                     std::vector<double> along_positive, std::vector<double> along_negative);
  bool hasStopShares() const { return !turn_positive_.empty(); }
  /// Stage 1's ramp per angle and direction (rad/s^2 of the equivalent velocity, >= 0: theta_dot_0_max
  /// over the ramp time at that speed, StopProfile::ramp_acceleration). The ramp time scales with
  /// theta_dot_0 (every limit it comes from does), so the acceleration holds at any speed. Throws
  /// std::invalid_argument on wrong sizes or values.
  void setRampAccelerations(std::vector<double> positive, std::vector<double> negative);
  bool hasRampAccelerations() const { return !ramp_positive_.empty(); }
  /// The ramp acceleration of the table angle nearest to `theta` in `direction`'s sign; `fallback`
  /// when the table has none.
  double rampAcceleration(double theta, double direction, double fallback) const;
  /// Drops the shares (release/stop_split false: the whole stop taken as across the tool).
  void clearStopShares();
  /// The shares of the table angle nearest to `theta` in `direction`'s sign, into *turn and
  /// *along; false (and both untouched) when the table has none.
  bool stopShares(double theta, double direction, double* turn, double* along) const;

  /// The per-angle columns as set (empty: not set), towards larger angles when `positive`: what a
  /// copy of the table (a message) carries.
  const std::vector<double>& rotationFractions(bool positive) const {
    return positive ? fraction_positive_ : fraction_negative_;
  }
  const std::vector<double>& stopDecelerations(bool positive) const { return positive ? stop_positive_ : stop_negative_; }
  const std::vector<double>& turnShares(bool positive) const { return positive ? turn_positive_ : turn_negative_; }
  const std::vector<double>& alongShares(bool positive) const { return positive ? along_positive_ : along_negative_; }
  const std::vector<double>& rampAccelerations(bool positive) const { return positive ? ramp_positive_ : ramp_negative_; }

 private:
  std::size_t nearestAngle(double theta) const;
  /// The entry of a per-angle table (positive or negative by `direction`'s sign) at the table
  /// angle nearest to `theta`; `fallback` when the table is empty or theta is not finite.
  double atNearestAngle(const std::vector<double>& positive, const std::vector<double>& negative, double theta,
                        double direction, double fallback) const;

  std::vector<double> angles_, max_positive_, max_negative_;
  std::vector<double> fraction_positive_, fraction_negative_;
  std::vector<double> stop_positive_, stop_negative_;
  std::vector<double> turn_positive_, turn_negative_, along_positive_, along_negative_;
  std::vector<double> ramp_positive_, ramp_negative_;
};

/// The stage-2 stop an action of `velocity` from `theta` ends with: `configured`, with the
/// envelope's deceleration and shares at that angle and direction instead when `from_envelope`
/// (where the table has them), and its stage-1 ramp acceleration where `configured` names a grip
/// (StopProfile::grip_distance > 0: the ramp's slip modelled). What the planner predicts with and
/// what the executor expects to measure.
StopProfile stopFor(const VelocityEnvelope& envelope, bool from_envelope, const StopProfile& configured, double theta,
                    double velocity);

}  // namespace baxter_pivoting
