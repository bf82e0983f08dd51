// The joint move's timing: one cosine, or cosine ramps around a cruise at the slowest joint's limit.
#include "baxter_pivoting/execution/joint_move.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {

namespace {
void requireFiniteValue(double x, const std::string& name) { validation::requireFinite(x, name); }
void requirePositiveValue(double x, const std::string& name) { validation::requirePositive(x, name); }
constexpr double kPi = 3.14159265358979323846;
}  // namespace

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

}  // namespace baxter_pivoting
