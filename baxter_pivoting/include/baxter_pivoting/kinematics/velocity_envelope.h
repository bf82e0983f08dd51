// The velocity envelope: the largest initial angular velocity theta_dot_0 (paper Eq. 7) the arm
// delivers from its start pose, per tool angle and pivot direction, within the URDF's joint velocity
// and position limits and the joints' acceleration limits (joint_acceleration_limits.h). ROS-free.
//
// Two parts:
//  - VelocityEnvelope: the table (tool angle -> max |theta_dot_0| towards +theta and towards
//    -theta). Plain data, shared by the planner (it plans within it: mdp config `envelope`) and the
//    executor (it checks a plan against it with a tolerance, so a plan exactly at the limit passes).
//  - checkStage1 / maxInitialVelocity / computeVelocityEnvelope: the table from the kinematics, by
//    running a stage-1 law (Stage1Law: the executor's fixed pivot-frame twist, or kEq7, which
//    prescribes only Eq. 7 and the pivot plane) with a cosine ramp and a cruise on the kinematic
//    model, then the stage-2 stop at the joints' acceleration limits.
//  - stage1JointVelocities / stage1RampTime: the same law for the executor's control loop, so that
//    what it commands is what the table promised.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <string>
#include <vector>

#include "baxter_pivoting/dynamics/release_model.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"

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

/// How stage 1 turns theta_dot_0 into joint velocities.
enum class Stage1Law {
  /// The executor's law today: the pivot point moves along r_perp and the gripper turns about the
  /// pivot axis by `rotation_fraction` of theta_dot_0 (a fixed six-dimensional twist).
  kFixedTwist,
  /// Only what Eq. 7 and the plane need: v . r_perp / r + omega_z = theta_dot_0, no velocity along
  /// the pivot axis, no tilt of the pivot plane (four equations). The pivot point's motion along
  /// the tool and the split between translation and rotation are left to the joints, shared by
  /// their velocity limits (weighted least norm; a joint that could not stop from its limit within
  /// max_stop_time is weighted by the speed it can stop from): a wrist flick uses w1 at any tool
  /// angle, the slow shoulder and elbow only as much as they must.
  kEq7,
};

/// The executor's stage-1 law and the limits it must respect (config/executor.yaml stage1/*,
/// kinematics/*; config/robot.yaml joint_acceleration_limits).
struct Stage1Settings {
  Stage1Law law = Stage1Law::kFixedTwist;
  double rotation_fraction = 0.15;  ///< kFixedTwist: of theta_dot_0 from turning the gripper about the pivot axis
  double damping = 0.005;           ///< damped least squares lambda
  double horizon = 0.1;             ///< s: a joint must not reach a position limit within it
  double cruise_time = 0.05;        ///< s at full speed before the stop
  double max_linear_acceleration = std::numeric_limits<double>::infinity();   ///< m/s^2, pivot point
  double max_angular_acceleration = std::numeric_limits<double>::infinity();  ///< rad/s^2, gripper
  std::vector<double> joint_accelerations;  ///< rad/s^2 per joint (empty: unlimited)
  double max_distance = std::numeric_limits<double>::infinity();  ///< m of pivot-point travel
  /// N m the grip may transmit to the tool during the ramp (J alpha + m r a . r_perp about the
  /// pivot); infinity: unlimited. Sets a ramp time like the two accelerations above, for any law.
  double max_grip_torque = std::numeric_limits<double>::infinity();
  double min_twist_scale = 1.0;     ///< fraction of the twist the joints must deliver at every instant
  double max_tracking_error = 0.02; ///< relative theta_dot_0 error at the stop (damping near singularities)
  /// s the stage-2 stop may take at the joint accelerations: Eq. 7 assumes an instantaneous stop,
  /// and while the arm decelerates friction already slows the released tool (by up to c / J ~ 95
  /// rad/s^2 at the firmest grip, so about 95 * t_stop / 2 rad/s are lost). Infinity: unlimited.
  double max_stop_time = std::numeric_limits<double>::infinity();
  double time_step = 0.002;         ///< s, integration of the simulated motion
  /// Throws std::invalid_argument naming the bad setting (dof: the chain's joint count).
  void validate(int dof) const;
};

/// Where stage 1 starts and what it moves.
struct Stage1Setup {
  Eigen::VectorXd start_pose;                                       ///< rad, chain order
  Eigen::Isometry3d tip_T_pivot = Eigen::Isometry3d::Identity();    ///< the pivot frame in the tip frame
  double tool_radius = 0.084;                                       ///< m, pivot to centre of mass
  double tool_mass = 0.024;                                         ///< kg (the grip torque)
  double tool_inertia = 0.000057248;                                ///< kg m^2 about the com
  /// How an instantaneous stop hands the pivot's velocity to the tool (dynamics/release_model.h):
  /// Eq. 7's v . r_perp / L + omega_g with L = couplingLength().
  InertialCoupling coupling = InertialCoupling::kEq7;
  Stage1Settings stage1;

  /// The lever L of `coupling` for this tool.
  double couplingLength() const;
};

/// The joint velocities stage 1 commands at q for `theta_dot0` (rad/s, sign = direction) with the
/// tool at `theta`, at `ramp_scale` in [0, 1] of the full speed (the ramp): the executor's call in
/// every control cycle. Scaled down uniformly (as ArmKinematics::twistToJointVelocities does) when
/// a joint's velocity or position limit would be passed; the fraction left in *scale.
Eigen::VectorXd stage1JointVelocities(const ArmKinematics& arm, const Eigen::VectorXd& q, const Stage1Setup& setup,
                                      double theta, double theta_dot0, double ramp_scale, double* scale);

/// The stage-1 ramp time (s) for `theta_dot0` from the joint velocities it needs at the start pose
/// and the settings' joint, pivot-point and grip limits (a cosine ramp peaks at pi/2 its mean).
double stage1RampTime(const ArmKinematics& arm, const Stage1Setup& setup, double theta, double theta_dot0);

/// What limits stage 1 first.
enum class Stage1Limit {
  kNone,           ///< deliverable
  kJointVelocity,  ///< a joint would exceed its URDF velocity limit
  kJointPosition,  ///< a joint would reach a position limit (during stage 1, or in the stop)
  kTravel,         ///< the pivot point would travel more than max_distance
  kTracking,       ///< the delivered theta_dot_0 is off by more than max_tracking_error
  kStopTime,       ///< the stop would take longer than max_stop_time (the binding joint: the slowest)
};
std::string toString(Stage1Limit limit);

struct Stage1Check {
  bool feasible = false;
  Stage1Limit limit = Stage1Limit::kNone;
  int joint = -1;               ///< the binding joint (velocity / position), -1 otherwise
  double ramp_time = 0.0;       ///< s, from the joint / pivot accelerations
  double stop_time = 0.0;       ///< s the stage-2 stop takes at the joint accelerations (0: unlimited)
  double travel = 0.0;          ///< m of pivot-point travel until the stop command
  double min_scale = 1.0;       ///< smallest fraction of the twist the limits allowed
  double delivered = 0.0;       ///< rad/s, theta_dot_0 an instantaneous stop would give at the end
  /// Of `delivered`, at the stop command: the gripper's turn and the pivot point's motion along the
  /// tool (StopProfile's shares; 0 when nothing was delivered).
  double turn_share = 0.0;
  double along_share = 0.0;
  Eigen::VectorXd peak_velocity;  ///< rad/s per joint at the stop command
  Eigen::VectorXd stop_pose;      ///< rad per joint at the stop command
};

/// Why a check failed, for an abort message: e.g. "the velocity limit of left_w1 binds" or "the
/// stop would take 0.045 s (left_s0), more than max_stop_time"; "deliverable" when it passed.
std::string describe(const Stage1Check& check, const ArmKinematics& arm);

/// Where each joint comes to rest from `velocity` at `position` when it decelerates at its limit
/// `accelerations` (rad/s^2; empty: an instantaneous stop): the stage-2 stop checkStage1 checks
/// and a reach plans its stop point with.
Eigen::VectorXd restAfterStop(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity,
                              const std::vector<double>& accelerations);

/// Runs stage 1 for `theta_dot0` (rad/s, sign = direction) with the tool at `theta` on the model:
/// feasible when every instant delivers the full twist and the stop stays inside the joint limits.
/// Throws std::invalid_argument on bad input.
Stage1Check checkStage1(const ArmKinematics& arm, const Stage1Setup& setup, double theta, double theta_dot0);

struct EnvelopePoint {
  double theta = 0.0;
  double rotation_fraction = 0.0;  ///< the stage-1 rotation fraction this point was found with
  int direction = 1;           ///< +1 towards larger angles, -1 towards smaller
  double max_velocity = 0.0;   ///< rad/s, the largest deliverable |theta_dot_0| (<= the search cap)
  Stage1Check binding;         ///< the check just above max_velocity: which limit binds (kNone at the cap)
  Stage1Check at_limit;        ///< the check at max_velocity (stop time, ramp, joint speeds)
};

/// The largest deliverable |theta_dot_0| in `direction` (+1 / -1) at `theta`, by bisection on
/// checkStage1 to `resolution` rad/s, searching no higher than `cap` rad/s.
EnvelopePoint maxInitialVelocity(const ArmKinematics& arm, const Stage1Setup& setup, double theta, int direction,
                                 double cap = 40.0, double resolution = 0.005);

/// maxInitialVelocity for each rotation fraction of `fractions` (the setup's own when empty): the
/// point with the largest theta_dot_0_max (the first of equals).
EnvelopePoint bestInitialVelocity(const ArmKinematics& arm, const Stage1Setup& setup, double theta, int direction,
                                  const std::vector<double>& fractions, double cap = 40.0, double resolution = 0.005);

/// bestInitialVelocity at every angle of `angles` in both directions; the points (both directions
/// per angle, + first) in *points when not null, and each point's rotation fraction in the table
/// (VelocityEnvelope::rotationFraction) when `fractions` is not empty.
VelocityEnvelope computeVelocityEnvelope(const ArmKinematics& arm, const Stage1Setup& setup,
                                         const std::vector<double>& angles, double cap = 40.0,
                                         std::vector<EnvelopePoint>* points = nullptr,
                                         const std::vector<double>& fractions = {});

/// The pivot frame's z axis in the base frame at q (for keeping the pivot plane horizontal).
Eigen::Vector3d pivotAxis(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::Isometry3d& tip_T_pivot);

}  // namespace baxter_pivoting
