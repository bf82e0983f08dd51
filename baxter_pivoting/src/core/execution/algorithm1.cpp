// Algorithm 1's per-attempt decisions: identification probes, plan checks, the stage-1 twist and
// the delivered initial velocity.
#include "baxter_pivoting/execution/algorithm1.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

// ---- Planning -------------------------------------------------------------------------------------
bool needsIdentification(bool vary_finger_distance, bool identified) { return vary_finger_distance && !identified; }

IdentificationProbe::IdentificationProbe(PlannedPivot plain, const std::vector<double>& tried, double closed_distance,
                                         double max_probability_loss, double max_contact_loss)
    : plain_(std::move(plain)),
      away_(tried.empty() ? std::vector<double>{closed_distance} : tried),
      max_probability_loss_(max_probability_loss),
      max_contact_loss_(max_contact_loss),
      finished_(tried.empty() && plain_.coulomb_bounded) {}

bool IdentificationProbe::offer(const PlannedPivot& probe) {
  if (finished_) return false;
  ++requests_;
  const bool repeated = std::find(away_.begin(), away_.end(), probe.finger_distance) != away_.end();
  // No candidate left, or the plain answer is that distance already: the plain answer stands.
  if (!probe.success || repeated || probe.finger_distance == plain_.finger_distance) {
    finished_ = true;
    return false;
  }
  // A NaN contact loss is not known to keep the tool: set aside as well.
  if (probe.steps_to_goal == plain_.steps_to_goal &&
      probe.success_probability >= plain_.success_probability - max_probability_loss_ &&
      probe.contact_loss_probability <= max_contact_loss_) {
    plain_ = probe;
    finished_ = true;
    return true;
  }
  away_.push_back(probe.finger_distance);
  if (requests_ >= kMaxRequests) finished_ = true;
  return false;
}

namespace {
bool containsDistance(const std::vector<double>& distances, double d) {
  return std::any_of(distances.begin(), distances.end(), [d](double x) { return std::abs(x - d) <= 1e-6; });
}
}  // namespace

void EstimateDistances::accepted(double distance, unsigned observations_used) {
  if (observations_used == used_) return;  // not used (an outlier): the estimate does not rest on it
  // One observation, or fewer than before: the estimate was reset before this one.
  if (observations_used <= 1 || observations_used < used_) distances_.clear();
  used_ = observations_used;
  if (observations_used > 0 && std::isfinite(distance) && !containsDistance(distances_, distance))
    distances_.push_back(distance);
}

void EstimateDistances::estimateChanged(unsigned observations_used) {
  if (observations_used == used_) return;
  // Another client reset, restored or added observations: what they rest on is not known here.
  if (observations_used < used_) distances_.clear();
  used_ = observations_used;
}

std::vector<double> EstimateDistances::together(const std::vector<double>& goal_tried) const {
  std::vector<double> out = goal_tried;
  for (double d : distances_)
    if (!containsDistance(out, d)) out.push_back(d);
  return out;
}

bool exceedsLimit(double value, double limit) {
  return std::abs(value) > limit + 1e-9 * std::max(1.0, std::abs(limit));
}

std::string plannedPivotProblem(const PlannedPivot& a, double max_initial_velocity, const GripperMapping& gripper) {
  if (!std::isfinite(a.initial_velocity) || !std::isfinite(a.finger_distance) || !std::isfinite(a.predicted_stop_time))
    return "the planner returned a non-finite action";
  if (a.initial_velocity == 0.0)
    return "the planner's best action does not move the tool (theta_dot_0 = 0, steps_to_goal " +
           formatNumber(a.steps_to_goal) + "): " + a.message;
  if (exceedsLimit(a.initial_velocity, max_initial_velocity))
    return "the planner asked for theta_dot_0 = " + formatNumber(a.initial_velocity) +
           " rad/s but the arm delivers at most " + formatNumber(max_initial_velocity) +
           " rad/s from the start pose (executor stage1/max_initial_velocity binds: lower the planner's "
           "velocity limit to match)";
  if (a.finger_distance <= gripper.closed_distance || a.finger_distance >= gripper.open_distance)
    return "the planner's finger distance " + formatNumber(a.finger_distance) + " m is outside the gripper's range (" +
           formatNumber(gripper.closed_distance) + ", " + formatNumber(gripper.open_distance) + ") m";
  return "";
}

std::string envelopeProblem(const VelocityEnvelope& envelope, double angle, double initial_velocity) {
  if (envelope.empty() || envelope.allows(angle, initial_velocity)) return "";
  return "the planner asked for theta_dot_0 = " + formatNumber(initial_velocity) + " rad/s but the arm delivers at most " +
         formatNumber(envelope.limit(angle, initial_velocity)) + " rad/s at " + formatNumber(angle) + " rad towards " +
         (initial_velocity >= 0.0 ? "larger" : "smaller") +
         " angles from the start pose (the velocity envelope, /pivot/envelope/*, binds: the planner should plan within it)";
}

double planningStartAngle(double measured, double min_target, double tolerance) {
  return measured < min_target && measured > min_target - tolerance ? min_target : measured;
}

double planningStartAngle(double measured, double min_target, double tolerance, double target) {
  const double clamped = planningStartAngle(measured, min_target, tolerance);
  const bool was_outside = std::abs(measured - target) > tolerance;
  return was_outside && std::abs(clamped - target) <= tolerance ? measured : clamped;
}

// ---- Stage 1 --------------------------------------------------------------------------------------
double initialVelocityFromPivotTwist(const Eigen::Matrix3d& base_R_pivot, const Twist& pivot_twist, double theta,
                                     double radius) {
  const Eigen::Matrix3d pivot_R_base = base_R_pivot.transpose();
  const Eigen::Vector3d v = pivot_R_base * pivot_twist.head<3>(), w = pivot_R_base * pivot_twist.tail<3>();
  return angularVelocityFromGripper(v.x(), v.y(), w.z(), theta, radius);
}

PivotMotionShares pivotMotionShares(const Eigen::Matrix3d& base_R_pivot, const Twist& pivot_twist, double theta,
                                    double radius) {
  const Eigen::Matrix3d pivot_R_base = base_R_pivot.transpose();
  const Eigen::Vector3d v = pivot_R_base * pivot_twist.head<3>(), w = pivot_R_base * pivot_twist.tail<3>();
  return pivotMotionShares(v.x(), v.y(), w.z(), theta, radius);
}

DeliveredVelocity deliveredInitialVelocity(double measured, double planned, double twist_scale) {
  DeliveredVelocity out;
  out.commanded = twist_scale * planned;
  out.measured = std::isfinite(measured) &&
                 std::abs(measured - out.commanded) <= kMeasuredVelocityTrust * std::abs(out.commanded);
  out.value = out.measured ? measured : out.commanded;
  return out;
}

double measuredStopDeceleration(const std::vector<StopSample>& samples, double cruise_velocity) {
  const double v0 = std::abs(cruise_velocity);
  if (!(v0 > 0.0) || !std::isfinite(v0)) return std::numeric_limits<double>::quiet_NaN();
  double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
  // The stop cannot have begun before a sample that still shows the cruise: a late first zero
  // command (a stalled loop) would otherwise count as a slow stop (222 rad/s^2 read where the
  // joints stopped at ~1140, and the fit's xi fell to 5.3).
  const auto along = [cruise_velocity](const StopSample& s) { return cruise_velocity < 0 ? -s.velocity : s.velocity; };
  double origin = 0.0;
  for (const StopSample& s : samples) {
    const double v = along(s);
    if (std::isfinite(v) && std::isfinite(s.t) && v > 0.95 * v0) origin = std::max(origin, s.t);
  }
  for (const StopSample& s : samples) {
    const double v = along(s);
    if (!std::isfinite(v) || !std::isfinite(s.t) || v < 0.05 * v0 || v > 0.95 * v0) continue;
    n += 1;
    st += s.t;
    sv += v;
    stt += s.t * s.t;
    stv += s.t * v;
  }
  if (n == 1) return st > origin ? (v0 - sv) / (st - origin) : std::numeric_limits<double>::quiet_NaN();
  const double det = n * stt - st * st;
  if (n < 2 || !(det > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double slope = (n * stv - st * sv) / det;
  return slope < 0.0 ? -slope : std::numeric_limits<double>::quiet_NaN();
}

double stopResolution(const std::vector<StopSample>& samples) {
  std::vector<double> spacing;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const double dt = samples[k].t - samples[k - 1].t;
    if (std::isfinite(dt) && dt > 0.0) spacing.push_back(dt);
  }
  if (spacing.empty()) return std::numeric_limits<double>::infinity();
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  return spacing[spacing.size() / 2];
}

double reportedStopDeceleration(double measured, double expected, double speed, double resolution) {
  if (!(std::isfinite(measured) && measured > 0.0) || !std::isfinite(expected) || !(expected > 0.0)) return expected;
  const double v = std::abs(speed);
  if (!(v > 0.0) || !std::isfinite(v) || !std::isfinite(resolution) || !(resolution > 0.0)) return expected;
  const double measured_time = v / measured, expected_time = v / expected;
  // A stop with a single sample on its ramp is timed against the stop command: off by up to a
  // period and the command's latency. Two periods apart is a stop the samples really resolve.
  if (std::abs(measured_time - expected_time) <= 2.0 * resolution || measured_time < resolution) return expected;
  return measured;
}

double cruiseAngle(const std::vector<AngleSample>& samples, double from, double until, double latest) {
  double held_time = -std::numeric_limits<double>::infinity(), held = std::numeric_limits<double>::quiet_NaN();
  double opening_time = std::numeric_limits<double>::infinity(), opening = std::numeric_limits<double>::quiet_NaN();
  for (const AngleSample& s : samples) {
    if (!std::isfinite(s.angle) || s.time < from) continue;
    if (s.time <= until && s.time > held_time) {
      held_time = s.time;
      held = s.angle;
    } else if (s.time > until && s.time <= latest && s.time < opening_time) {
      opening_time = s.time;
      opening = s.angle;
    }
  }
  return std::isfinite(held) ? held : opening;
}

// ---- Observation --------------------------------------------------------------------------------
bool failedObservationMeansLostTool(const std::string& message) {
  for (const char* prefix : {"tag not seen", "tool never still"})
    if (message.rfind(prefix, 0) == 0) return true;
  return false;
}

}  // namespace baxter_pivoting
