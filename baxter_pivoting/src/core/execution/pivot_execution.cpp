// Stage timing, gripper mapping, goal checks and attempt bookkeeping for the executor.
#include "baxter_pivoting/execution/pivot_execution.h"

#include "baxter_pivoting/util/validation.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"

#include "baxter_pivoting/dynamics/pivot_dynamics.h"

namespace baxter_pivoting {

namespace {
using validation::requireNonNegative;
void requireFiniteValue(double x, const std::string& name) { validation::requireFinite(x, name); }
void requirePositiveValue(double x, const std::string& name) { validation::requirePositive(x, name); }
constexpr double kPi = 3.14159265358979323846;
}  // namespace

// ---- Gripper mapping ------------------------------------------------------------------------------
void GripperMapping::validate() const {
  requireNonNegative(closed_distance, "gripper closed distance");
  requireNonNegative(open_distance, "gripper open distance");
  if (open_distance <= closed_distance)
    throw std::invalid_argument("gripper open distance (" + formatNumber(open_distance) +
                                ") must exceed the closed distance (" + formatNumber(closed_distance) + ")");
}

double GripperMapping::percentFromDistance(double distance) const {
  requireFiniteValue(distance, "finger distance");
  const double p = 100.0 * (distance - closed_distance) / (open_distance - closed_distance);
  return std::clamp(p, 0.0, 100.0);
}

double GripperMapping::distanceFromPercent(double percent) const {
  return closed_distance + percent / 100.0 * (open_distance - closed_distance);
}

// ---- Stage 1 --------------------------------------------------------------------------------------
double PivotPointVelocity::linearSpeed() const { return std::hypot(v_x, v_y); }

PivotPointVelocity stage1Velocity(double theta_dot0, double theta, double radius, double rotation_fraction) {
  requireFiniteValue(theta_dot0, "initial angular velocity");
  requireFiniteValue(theta, "tool angle");
  requirePositiveValue(radius, "tool radius");
  requireFiniteValue(rotation_fraction, "rotation fraction");
  if (rotation_fraction < 0.0 || rotation_fraction > 1.0)
    throw std::invalid_argument("rotation fraction must be in [0, 1] (got " + formatNumber(rotation_fraction) + ")");
  PivotPointVelocity v;
  v.omega_z = rotation_fraction * theta_dot0;
  // Eq. 7 backwards, in the one place it is written (the dynamics core).
  gripperVelocityForAngularVelocity(theta_dot0, v.omega_z, theta, radius, &v.v_x, &v.v_y);
  return v;
}

double Stage1Profile::scaleAt(double t) const {
  if (t <= 0.0) return 0.0;
  if (t >= ramp_time) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * t / ramp_time));
}

double Stage1Profile::travelAt(double t) const {
  if (t <= 0.0) return 0.0;
  if (t >= ramp_time) return 0.5 * ramp_time + (t - ramp_time);
  return 0.5 * t - ramp_time / (2.0 * kPi) * std::sin(kPi * t / ramp_time);
}

double Stage1Profile::peakScaleRate() const { return ramp_time > 0.0 ? 0.5 * kPi / ramp_time : 0.0; }

double Stage1Profile::timeAtScale(double scale) const {
  return ramp_time / kPi * std::acos(1.0 - 2.0 * std::min(1.0, std::max(0.0, scale)));
}

Stage1Profile makeStage1Profile(const PivotPointVelocity& velocity, double max_linear_acceleration,
                                double max_angular_acceleration, double cruise_time) {
  requirePositiveValue(max_linear_acceleration, "stage-1 linear acceleration");
  requirePositiveValue(max_angular_acceleration, "stage-1 angular acceleration");
  requireNonNegative(cruise_time, "stage-1 cruise time");
  requireFiniteValue(velocity.v_x, "pivot velocity x");
  requireFiniteValue(velocity.v_y, "pivot velocity y");
  requireFiniteValue(velocity.omega_z, "gripper angular velocity");
  // The cosine ramp's peak acceleration is (pi/2) * speed / ramp_time.
  const double linear = 0.5 * kPi * velocity.linearSpeed() / max_linear_acceleration;
  const double angular = 0.5 * kPi * std::abs(velocity.omega_z) / max_angular_acceleration;
  Stage1Profile profile;
  profile.ramp_time = std::max(linear, angular);
  profile.cruise_time = cruise_time;
  return profile;
}

JointMove::JointMove(std::vector<double> from, std::vector<double> to, double max_velocity, double max_acceleration)
    : JointMove(from, to, std::vector<double>(from.size(), max_velocity), max_acceleration) {}

JointMove::JointMove(std::vector<double> from, std::vector<double> to, const std::vector<double>& max_velocities,
                     double max_acceleration)
    : from_(std::move(from)), to_(std::move(to)) {
  if (from_.size() != to_.size() || max_velocities.size() != from_.size())
    throw std::invalid_argument("joint move: " + formatNumber(from_.size()) + " start and " +
                                formatNumber(to_.size()) + " target joints, " + formatNumber(max_velocities.size()) +
                                " velocity limits");
  requirePositiveValue(max_acceleration, "joint move acceleration");
  double largest = 0.0, slowest = 0.0;
  for (size_t i = 0; i < from_.size(); ++i) {
    requireFiniteValue(from_[i], "joint move start");
    requireFiniteValue(to_[i], "joint move target");
    requirePositiveValue(max_velocities[i], "joint move velocity");
    largest = std::max(largest, std::abs(to_[i] - from_[i]));
    slowest = std::max(slowest, std::abs(to_[i] - from_[i]) / max_velocities[i]);
  }
  // Cosine profile over T for a distance D: peak velocity (pi/2) D/T, peak acceleration (pi^2/2) D/T^2.
  duration_ = std::max(0.5 * kPi * slowest, kPi * std::sqrt(0.5 * largest / max_acceleration));
  // The cruising profile: the fraction's rate ramps (cosine) to 1 / slowest, where the slowest joint
  // is at its velocity limit, in ramp = (pi/2) largest / (slowest a) (the peak acceleration of the
  // joint that moves farthest is then a), cruises, and ramps down; T = ramp + slowest. It needs room
  // for both ramps (each covers half its rate times its time).
  if (slowest > 0.0) {
    const double ramp = 0.5 * kPi * largest / (slowest * max_acceleration);
    if (ramp <= slowest && ramp + slowest < duration_) {
      ramp_ = ramp;
      cruise_ = 1.0 / slowest;
      duration_ = ramp + slowest;
    }
  }
}

double JointMove::progress(double t) const {
  if (duration_ <= 0.0 || t >= duration_) return 1.0;
  if (t <= 0.0) return 0.0;
  if (ramp_ <= 0.0) return 0.5 * (1.0 - std::cos(kPi * t / duration_));
  // Each ramp covers cruise * ramp / 2 of the way; the ramp down mirrors the ramp up.
  const auto up = [this](double u) { return cruise_ * (0.5 * u - ramp_ / (2.0 * kPi) * std::sin(kPi * u / ramp_)); };
  if (t < ramp_) return up(t);
  if (t > duration_ - ramp_) return 1.0 - up(duration_ - t);
  return cruise_ * (t - 0.5 * ramp_);
}

double JointMove::rate(double t) const {
  if (duration_ <= 0.0 || t <= 0.0 || t >= duration_) return 0.0;
  if (ramp_ <= 0.0) return 0.5 * kPi / duration_ * std::sin(kPi * t / duration_);
  const double u = std::min({t, duration_ - t, ramp_});
  return cruise_ * 0.5 * (1.0 - std::cos(kPi * u / ramp_));
}

std::vector<double> JointMove::at(double t) const {
  const double s = progress(t);
  std::vector<double> q(from_.size());
  for (size_t i = 0; i < q.size(); ++i) q[i] = t >= duration_ ? to_[i] : from_[i] + s * (to_[i] - from_[i]);
  return q;
}

std::vector<double> JointMove::velocityAt(double t) const {
  std::vector<double> v(from_.size(), 0.0);
  const double ds = rate(t);
  for (size_t i = 0; i < v.size(); ++i) v[i] = ds * (to_[i] - from_[i]);
  return v;
}

// ---- Stage 2 and 3 timing -------------------------------------------------------------------------
void GripperTiming::validate() const {
  requireNonNegative(latency, "gripper latency");
  requirePositiveValue(speed, "gripper speed");
}

double GripperTiming::travelTime(double from, double to) const {
  requireFiniteValue(from, "finger distance");
  requireFiniteValue(to, "finger distance");
  return latency + std::abs(to - from) / speed;
}

double releaseCommandTime(const GripperTiming& gripper, double current_distance, double target_distance,
                          double sync_offset) {
  gripper.validate();
  requireFiniteValue(sync_offset, "release sync offset");
  return sync_offset - gripper.travelTime(current_distance, target_distance);
}

double regripCommandTime(const GripperTiming& gripper, double release_distance, double grip_distance,
                         double arm_stop_duration, double predicted_stop_time) {
  gripper.validate();
  requireNonNegative(arm_stop_duration, "arm stop duration");
  requireNonNegative(predicted_stop_time, "predicted stop time");
  return arm_stop_duration + predicted_stop_time - gripper.travelTime(release_distance, grip_distance);
}

InPlaneGravity planeGravityFromPivotFrame(double g_x, double g_y, double horizontal_threshold) {
  requireFiniteValue(g_x, "gravity x in the pivot frame");
  requireFiniteValue(g_y, "gravity y in the pivot frame");
  requireNonNegative(horizontal_threshold, "horizontal threshold");
  if (std::hypot(g_x, g_y) <= horizontal_threshold) return {};
  return InPlaneGravity::fromPivotFrame(g_x, g_y);
}

// ---- Goals ----------------------------------------------------------------------------------------
std::string clipEchoed(const std::string& text, size_t max_chars) {
  if (text.size() <= max_chars) return text;
  return text.substr(0, max_chars) + "... (" + formatNumber(text.size()) + " characters)";
}

ResolvedGoal resolveGoal(const PivotGoalRequest& goal, const PivotGoalLimits& limits, double default_tolerance,
                         unsigned default_max_attempts) {
  ResolvedGoal out;
  auto reject = [&out](const std::string& why) {
    out.valid = false;
    out.reason = why;
    return out;
  };
  if (!std::isfinite(goal.target_angle)) return reject("target_angle must be finite (got " + formatNumber(goal.target_angle) + ")");
  if (goal.target_angle < limits.min_target || goal.target_angle > limits.max_target)
    return reject("target_angle " + formatNumber(goal.target_angle) + " rad is outside [" + formatNumber(limits.min_target) + ", " +
                  formatNumber(limits.max_target) + "]");
  if (!std::isfinite(goal.tolerance)) return reject("tolerance must be finite (got " + formatNumber(goal.tolerance) + ")");
  if (goal.tolerance < 0.0) return reject("tolerance must be >= 0 (got " + formatNumber(goal.tolerance) + "; 0 = default)");
  if (goal.tolerance > limits.max_tolerance)
    return reject("tolerance " + formatNumber(goal.tolerance) + " rad exceeds the limit " + formatNumber(limits.max_tolerance));
  if (goal.max_attempts > limits.max_attempts)
    return reject("max_attempts " + formatNumber(goal.max_attempts) + " exceeds the limit " +
                  formatNumber(limits.max_attempts));
  const std::string side = goal.side.empty() ? limits.configured_side : goal.side;
  if (side != "left" && side != "right")
    return reject("side must be \"left\", \"right\" or empty (got \"" + clipEchoed(side) + "\")");
  if (side != limits.configured_side)
    return reject("side \"" + side + "\" is not the arm this executor was started for (\"" + limits.configured_side +
                  "\": the tool, camera and frames are configured for it)");
  out.valid = true;
  out.target_angle = goal.target_angle;
  out.tolerance = goal.tolerance > 0.0 ? goal.tolerance : default_tolerance;
  out.max_attempts = goal.max_attempts > 0 ? goal.max_attempts : default_max_attempts;
  out.side = side;
  return out;
}

// ---- Attempt log ----------------------------------------------------------------------------------
std::string AttemptLog::csvHeader() {
  return "goal,attempt,target_angle,tolerance,start_angle,initial_velocity,finger_distance,gravity,predicted_angle,"
         "observed_angle,mu,xi,reached";
}

std::string AttemptLog::csvLines() const {
  std::ostringstream os;
  os << std::setprecision(10);
  for (const auto& e : entries_) {
    os << label_ << ',' << e.attempt << ',' << e.target_angle << ',' << e.tolerance << ',' << e.start_angle << ',' << e.initial_velocity
       << ',' << e.finger_distance << ',' << e.gravity << ',' << e.predicted_angle << ',' << e.observed_angle << ','
       << e.mu << ',' << e.xi << ',' << (e.reached ? 1 : 0) << '\n';
  }
  return os.str();
}

bool AttemptLog::appendCsv(const std::string& path, std::string* error) const {
  bool needs_header = true;
  {
    std::ifstream in(path);
    if (in.good() && in.peek() != std::ifstream::traits_type::eof()) needs_header = false;
  }
  std::ofstream out(path, std::ios::app);
  if (!out) {
    if (error) *error = "cannot open " + path + " for appending";
    return false;
  }
  if (needs_header) out << csvHeader() << '\n';
  out << csvLines();
  out.flush();
  if (!out) {
    if (error) *error = "writing " + path + " failed";
    return false;
  }
  return true;
}

}  // namespace baxter_pivoting
