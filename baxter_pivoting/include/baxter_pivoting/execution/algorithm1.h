// The decisions of one attempt of Algorithm 1 (Cruciani & Smith) that do not depend on ROS: which
// finger distances the identification probe asks the planner for, whether the executor can carry a
// plan out, where the plan starts from, the tip twist that drives the pivot point in stage 1 and
// the theta_dot_0 the stop handed the tool, and the per-attempt record. The pivot session
// (pivot_session.h: the attempt loop) and the executor node's stages 1-3 call these; the stage
// timing lives in stage1_profile.h and gripper_timing.h.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "baxter_pivoting/execution/attempt_log.h"
#include "baxter_pivoting/execution/gripper_mapping.h"
#include "baxter_pivoting/execution/stage1_profile.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"
#include "baxter_pivoting/util/copy_fields.h"

namespace baxter_pivoting {

/// The part of a planner answer (PlanPivot's response) the executor decides on.
struct PlannedPivot {
  bool success = false;
  std::string message;
  double initial_velocity = 0.0;     ///< rad/s, theta_dot_0*
  double finger_distance = 0.0;      ///< m, d*
  double predicted_stop_time = 0.0;  ///< s after the release
  int steps_to_goal = -1;            ///< 1 = this action reaches the goal
  double success_probability = 0.0;
  double contact_loss_probability = 0.0;  ///< P(d + finger error >= d0) under the planner's noise model
  bool coulomb_bounded = false;           ///< PlanAnswer::coulomb_bounded
};

// ---- Planning -------------------------------------------------------------------------------------

/// Whether this attempt looks for a finger distance that tells mu from xi (paper Eq. 10 needs
/// attempts at different distances): only while the estimate leaves a direction unconstrained.
bool needsIdentification(bool vary_finger_distance, bool identified);

/// The identification probe order. Nothing tried yet: ask for the distance farthest from the closed
/// gripper, i.e. the widest grip, whose outcome depends on mu almost alone (least squeeze); after
/// that, the distance farthest from those this goal tried, which pins xi. A candidate that costs a
/// step, or more than `max_probability_loss` of success probability, or whose predicted loss of
/// contact exceeds `max_contact_loss` (the widest grips are the likeliest to lose the tool), is set
/// aside and the next farthest is asked for, until the planner repeats one or the plain answer's
/// distance comes up: no accepted probe is likelier than `max_contact_loss` to lose the tool.
/// Nothing tried and a plain answer under the planner's Coulomb bound (PlanAnswer::coulomb_bounded,
/// the first pivot from a guess): no probe, the plain answer stands. The bound lets a grip of
/// squeeze s turn the tool at most ~sqrt(s) as fast, so the widest grip's safe pivot is the
/// slowest, turns a viscous tool least and its landing is the one the finger error swamps (0.04 rad
/// at 3 rad/s, 18.3 mm, in the paper's world: the fit then took xi to its bound); the firmest is
/// the one the estimator can use, and the probe follows from the next attempt.
/// Use: while (!finished()) offer(plan(awayFrom())).
class IdentificationProbe {
 public:
  /// More than any finger-distance grid has entries: each distance is asked at most once.
  static constexpr int kMaxRequests = 16;

  IdentificationProbe(PlannedPivot plain, const std::vector<double>& tried, double closed_distance,
                      double max_probability_loss, double max_contact_loss);
  bool finished() const { return finished_; }
  /// explore_away_from for the next request.
  const std::vector<double>& awayFrom() const { return away_; }
  /// Takes the planner's answer to awayFrom(). True when it replaces the plain answer.
  bool offer(const PlannedPivot& probe);
  /// The plan to execute: the accepted probe, else the plain answer.
  const PlannedPivot& chosen() const { return plain_; }

 private:
  PlannedPivot plain_;
  std::vector<double> away_;
  double max_probability_loss_;
  double max_contact_loss_;
  int requests_ = 0;
  bool finished_ = false;
};

/// The finger distances of the observations the current friction estimate rests on, kept across
/// goals: the identification probe asks away from these as well as from the goal's own attempts,
/// since two goals that each pivot once at the same distance leave mu and xi as confounded as two
/// attempts at that distance do (each goal alone would start with nothing tried).
class EstimateDistances {
 public:
  /// The estimator took an observation at `distance` (m) and its estimate now rests on
  /// `observations_used` of them: an unchanged count means it was not used (an outlier) and the
  /// distance is not kept; 1, or fewer than before, means the estimate was reset before it.
  void accepted(double distance, unsigned observations_used);
  /// A published estimate rests on `observations_used` observations: fewer than last seen (a
  /// reset, or a restore of fewer) forgets the kept distances; more (observations another client
  /// added) keeps them, as the estimate still rests on them.
  void estimateChanged(unsigned observations_used);
  /// `goal_tried` followed by the kept distances not already in it (within 1e-6 m).
  std::vector<double> together(const std::vector<double>& goal_tried) const;
  const std::vector<double>& distances() const { return distances_; }

 private:
  std::vector<double> distances_;
  unsigned used_ = 0;
};

/// True when |value| exceeds `limit` by more than rounding (a relative 1e-9): a plan at exactly
/// the configured velocity limit, which a planner's grid may hold as 21.000000000000004, is
/// within it.
bool exceedsLimit(double value, double limit);

/// Why the executor cannot carry `plan` out (empty when it can): non-finite numbers, an action that
/// does not move the tool, theta_dot_0 above `max_initial_velocity` (what the arm delivers from the
/// start pose), a finger distance outside the gripper's open range.
std::string plannedPivotProblem(const PlannedPivot& plan, double max_initial_velocity, const GripperMapping& gripper);

/// Why the arm cannot deliver `initial_velocity` (rad/s, sign = direction) with the tool at `angle`
/// (rad) by the velocity `envelope` (empty when it can, or when the envelope is empty): the
/// tolerant compare of VelocityEnvelope::allows, so a plan exactly at the limit passes. The message
/// names the limit and the direction.
std::string envelopeProblem(const VelocityEnvelope& envelope, double angle, double initial_velocity);

/// The angle to plan from: the planner's states start at the lowest target `min_target`, so a
/// measurement a hair below it (tag noise around a tool at rest there), within `tolerance`, is
/// planned from `min_target`; anything else is planned from where it is.
double planningStartAngle(double measured, double min_target, double tolerance);
/// As above, but never turns a miss into a hit: when the clamp would move a measurement outside the
/// goal region (target +- tolerance) into it (a downward pivot that overshot below min_target), the
/// measurement is planned from as it is (the planner's states reach below the lowest target).
double planningStartAngle(double measured, double min_target, double tolerance, double target);

// ---- Stage 1 --------------------------------------------------------------------------------------

using Twist = Eigen::Matrix<double, 6, 1>;  ///< linear (m/s) then angular (rad/s), base frame

/// theta_dot_0 an instantaneous stop hands the tool (Eq. 7) when the pivot point moves with
/// `pivot_twist` (base frame) and the pivot frame has orientation `base_R_pivot`, the tool at
/// `theta` (rad) with its centre of mass at `radius` (m).
double initialVelocityFromPivotTwist(const Eigen::Matrix3d& base_R_pivot, const Twist& pivot_twist, double theta,
                                     double radius);

/// Where a stage-1 twist's theta_dot_0 comes from (pivot_dynamics.h PivotMotionShares, at the lever
/// `radius`): across + turn is initialVelocityFromPivotTwist; the executor sends turn and along with
/// each observation.
PivotMotionShares pivotMotionShares(const Eigen::Matrix3d& base_R_pivot, const Twist& pivot_twist, double theta,
                                    double radius);

/// The initial velocity an attempt reports to the estimator.
struct DeliveredVelocity {
  double value = 0.0;     ///< rad/s
  bool measured = false;  ///< from the joints' velocities (else the command)
  double commanded = 0.0; ///< rad/s the arm was commanded: the plan's, times the limits' scale
};
/// A measured velocity further than this fraction of the command from it is not trusted.
constexpr double kMeasuredVelocityTrust = 0.25;
/// What the stop handed the tool: the measured theta_dot_0 (the arm's own velocity error, paper
/// Sec. III-D, then is measured instead of being folded into mu) when it is finite and within
/// kMeasuredVelocityTrust of the command (a glitch, or a joint state from before the cruise, is
/// not), else the command: `planned` times `twist_scale`, the smallest fraction of the twist the
/// joint limits allowed at full speed.
DeliveredVelocity deliveredInitialVelocity(double measured, double planned, double twist_scale);

/// One joint-state sample during the stage-2 stop: s since the stop command, and the
/// Eq.-7-equivalent velocity the joints had then (initialVelocityFromPivotTwist).
struct StopSample {
  double t;
  double velocity;
};
/// The stop's deceleration (rad/s^2 of the equivalent velocity, dynamics/release_model.h) from
/// the samples and the cruise's velocity: a least-squares line through the samples on the ramp
/// down (between 5 % and 95 % of the cruise, where the joints decelerate at their limits) when
/// there are two or more; with one, from the stop command, or from the last sample after it that
/// still shows the cruise, to it (so a late stop is not read as a slow one; still a lower bound,
/// by up to a sample period); NaN with none (joint states slower than the stop) or a cruise of 0.
double measuredStopDeceleration(const std::vector<StopSample>& samples, double cruise_velocity);
/// How finely the samples resolve the stop in time: the median spacing of their stamps (s);
/// infinity with fewer than two.
double stopResolution(const std::vector<StopSample>& samples);
/// What the observation reports for a stop from `speed` (rad/s of the equivalent velocity):
/// `expected` (the release model's: the envelope's at that angle from the arm's limits, or the
/// configured one) unless the measurement says the world stops differently. Joint states (100 Hz
/// on Baxter) resolve the stop's duration to about one sample period, `resolution`; a ~12 ms stop
/// gives one or two samples on the ramp, and measured 817-1253 rad/s^2 where the world stopped
/// at 1250 (and once 695 where 1317 were expected: one sample on the ramp, timed against the stop
/// command). So the measured deceleration stands only when its stop time differs from the
/// expected one by more than two periods of `resolution`, and is itself at least one period long
/// (a shorter stop is below what the samples can see); a slow joint (a 100 ms stop where 12 ms
/// were expected) is then measured, not assumed. Not finite or <= 0: `expected`. An
/// instantaneous belief stays.
double reportedStopDeceleration(double measured, double expected, double speed, double resolution);

/// One detected tool angle and its image's time (s, on any one clock).
struct AngleSample {
  double time;
  double angle;
};
/// The tool's angle in the cruise before the fingers opened, from the camera on the gripper: the
/// latest sample with `from` <= time <= `until` (s: the cruise's start and the fingers' first
/// motion); with none there, the earliest with `until` < time <= `latest` (the stop command: the
/// opening fingers still hold the tool most of the way, and a 30 Hz camera often has no frame in
/// the 20-35 ms before they move); NaN when neither has one. Stage 1's ramp may have slipped the
/// tool back in the closed grip; the estimator then predicts the release from this angle
/// (PivotObservation.release_angle).
double cruiseAngle(const std::vector<AngleSample>& samples, double from, double until, double latest);

// ---- Observation --------------------------------------------------------------------------------

/// Whether a failed measurement right after a pivot means the tool left the fingers, judged from
/// the tag node's reason: frames arrive but show no tag ("tag not seen"), or the tool never comes
/// to rest ("tool never still": spinning freely). Other failures (no camera, no transform, an
/// unusable image) are faults of the measurement, not of the grip.
bool failedObservationMeansLostTool(const std::string& tag_node_message);

// ---- Records --------------------------------------------------------------------------------------

/// The attempt as the action's result reports it, for any message type with AttemptRecord's fields
/// (the core never sees the generated type; test/ros/test_message_copies checks it against the real one).
/// The fields AttemptEntry shares with the action's AttemptRecord.
#define BAXTER_PIVOTING_ATTEMPT_RECORD_FIELDS(X) \
  X(attempt) X(start_angle) X(initial_velocity) X(finger_distance) X(gravity) X(predicted_angle) \
  X(observed_angle) X(mu) X(xi) X(reached)

template <typename Record>
Record toAttemptRecord(const AttemptEntry& from) {
  Record to;
  BAXTER_PIVOTING_ATTEMPT_RECORD_FIELDS(BAXTER_PIVOTING_COPY_FIELD)
  return to;
}

}  // namespace baxter_pivoting
