// The velocity envelope table (see velocity_envelope.h).
#include "baxter_pivoting/kinematics/velocity_envelope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("velocity envelope: " + what); }

/// A per-angle table for both directions (`what`, e.g. "stop decelerations"): one value per angle
/// (`count`) in each, every one `valid` (`rule` says how in the message).
template <typename Valid>
void checkPerAngle(const std::string& what, const std::vector<double>& positive, const std::vector<double>& negative,
                   std::size_t count, const char* rule, Valid valid) {
  if (positive.size() != count || negative.size() != count)
    fail(what + ": " + formatNumber(positive.size()) + " and " + formatNumber(negative.size()) + " for " +
         formatNumber(count) + " angles");
  for (const auto* v : {&positive, &negative})
    for (double x : *v)
      if (!valid(x)) fail(what + " must be " + rule + " (got " + formatNumber(x) + ")");
}

}  // namespace

// ---- The table ------------------------------------------------------------------------------------
VelocityEnvelope::VelocityEnvelope(std::vector<double> angles, std::vector<double> max_positive,
                                   std::vector<double> max_negative)
    : angles_(std::move(angles)), max_positive_(std::move(max_positive)), max_negative_(std::move(max_negative)) {
  if (angles_.empty()) fail("no angles");
  if (max_positive_.size() != angles_.size() || max_negative_.size() != angles_.size())
    fail(formatNumber(angles_.size()) + " angles but " + formatNumber(max_positive_.size()) + " positive and " +
         formatNumber(max_negative_.size()) + " negative limits");
  for (std::size_t i = 0; i < angles_.size(); ++i) {
    if (!std::isfinite(angles_[i])) fail("angle " + formatNumber(i) + " is not finite");
    if (i > 0 && !(angles_[i] > angles_[i - 1])) fail("angles must increase strictly");
    for (double v : {max_positive_[i], max_negative_[i]})
      if (!(v >= 0.0) || std::isnan(v)) fail("limits must be >= 0 (got " + formatNumber(v) + ")");
  }
}

double VelocityEnvelope::limit(double theta, double direction) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  const std::vector<double>& v = direction >= 0.0 ? max_positive_ : max_negative_;
  if (std::isnan(theta)) return 0.0;  // nowhere: nothing is deliverable
  if (theta <= angles_.front()) return v.front();
  if (theta >= angles_.back()) return v.back();
  const auto hi = std::upper_bound(angles_.begin(), angles_.end(), theta);
  const std::size_t j = static_cast<std::size_t>(hi - angles_.begin());
  if (angles_[j - 1] == theta) return v[j - 1];
  return std::min(v[j - 1], v[j]);
}

bool withinVelocityLimit(double velocity, double limit, double tolerance) {
  return std::isfinite(velocity) && std::abs(velocity) <= limit * (1.0 + tolerance) + tolerance;
}

bool VelocityEnvelope::allows(double theta, double velocity, double tolerance) const {
  if (empty()) return std::isfinite(velocity);
  return withinVelocityLimit(velocity, limit(theta, velocity), tolerance);
}

void VelocityEnvelope::scaleLimits(double factor) {
  if (!(factor > 0.0 && factor <= 1.0)) fail("the limits' scale must be in (0, 1] (got " + formatNumber(factor) + ")");
  for (auto* v : {&max_positive_, &max_negative_})
    for (double& x : *v) x *= factor;
}

double VelocityEnvelope::minimum(double direction) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  const std::vector<double>& v = direction >= 0.0 ? max_positive_ : max_negative_;
  return *std::min_element(v.begin(), v.end());
}

void VelocityEnvelope::setRotationFractions(std::vector<double> positive, std::vector<double> negative) {
  checkPerAngle("rotation fractions", positive, negative, angles_.size(), "in [0, 1]",
                [](double f) { return f >= 0.0 && f <= 1.0; });
  fraction_positive_ = std::move(positive);
  fraction_negative_ = std::move(negative);
}

std::size_t VelocityEnvelope::nearestAngle(double theta) const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < angles_.size(); ++i)
    if (std::abs(angles_[i] - theta) < std::abs(angles_[best] - theta)) best = i;
  return best;
}

double VelocityEnvelope::atNearestAngle(const std::vector<double>& positive, const std::vector<double>& negative,
                                        double theta, double direction, double fallback) const {
  if (positive.empty() || !std::isfinite(theta)) return fallback;
  const std::size_t best = nearestAngle(theta);
  return direction >= 0.0 ? positive[best] : negative[best];
}

double VelocityEnvelope::rotationFraction(double theta, double direction, double fallback) const {
  return atNearestAngle(fraction_positive_, fraction_negative_, theta, direction, fallback);
}

void VelocityEnvelope::setStopDecelerations(std::vector<double> positive, std::vector<double> negative) {
  checkPerAngle("stop decelerations", positive, negative, angles_.size(), "> 0", [](double b) { return b > 0.0; });
  stop_positive_ = std::move(positive);
  stop_negative_ = std::move(negative);
}

double VelocityEnvelope::stopDeceleration(double theta, double direction, double fallback) const {
  return atNearestAngle(stop_positive_, stop_negative_, theta, direction, fallback);
}

void VelocityEnvelope::setStopShares(std::vector<double> turn_positive, std::vector<double> turn_negative,
                                     std::vector<double> along_positive, std::vector<double> along_negative) {
  auto share = [](double x) { return std::abs(x) <= kMaxStopShare; };
  const std::string bound = "within +-" + formatNumber(kMaxStopShare);
  checkPerAngle("stop turn shares", turn_positive, turn_negative, angles_.size(), bound.c_str(), share);
  checkPerAngle("stop along shares", along_positive, along_negative, angles_.size(), bound.c_str(), share);
  turn_positive_ = std::move(turn_positive);
  turn_negative_ = std::move(turn_negative);
  along_positive_ = std::move(along_positive);
  along_negative_ = std::move(along_negative);
}

void VelocityEnvelope::setRampAccelerations(std::vector<double> positive, std::vector<double> negative) {
  checkPerAngle("ramp accelerations", positive, negative, angles_.size(), ">= 0 and finite",
                [](double a) { return a >= 0.0 && std::isfinite(a); });
  ramp_positive_ = std::move(positive);
  ramp_negative_ = std::move(negative);
}

double VelocityEnvelope::rampAcceleration(double theta, double direction, double fallback) const {
  return atNearestAngle(ramp_positive_, ramp_negative_, theta, direction, fallback);
}

void VelocityEnvelope::clearStopShares() {
  for (auto* v : {&turn_positive_, &turn_negative_, &along_positive_, &along_negative_}) v->clear();
}

bool VelocityEnvelope::stopShares(double theta, double direction, double* turn, double* along) const {
  if (turn_positive_.empty() || !std::isfinite(theta)) return false;
  const std::size_t best = nearestAngle(theta);
  *turn = direction >= 0.0 ? turn_positive_[best] : turn_negative_[best];
  *along = direction >= 0.0 ? along_positive_[best] : along_negative_[best];
  return true;
}

StopProfile stopFor(const VelocityEnvelope& envelope, bool from_envelope, const StopProfile& configured, double theta,
                    double velocity) {
  StopProfile s = configured;
  if (from_envelope) {
    s.deceleration = envelope.stopDeceleration(theta, velocity, configured.deceleration);
    envelope.stopShares(theta, velocity, &s.turn_share, &s.along_share);
    if (configured.grip_distance > 0.0)
      s.ramp_acceleration = envelope.rampAcceleration(theta, velocity, configured.ramp_acceleration);
  }
  return s;
}

}  // namespace baxter_pivoting
