#include "baxter_pivoting/execution/grasp_belief.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {
using validation::require;

GripperSettleWatch::GripperSettleWatch(double settle_time, double tolerance)
    : settle_time_(settle_time), tolerance_(tolerance) {
  require(std::isfinite(settle_time) && settle_time >= 0.0, "settle_time must be >= 0");
  require(std::isfinite(tolerance) && tolerance > 0.0, "tolerance must be > 0");
}

std::optional<ContactSample> GripperSettleWatch::add(double stamp, double distance, double force, bool moving) {
  if (moving || !std::isfinite(distance) || !std::isfinite(force) || !std::isfinite(stamp) ||
      (resting_ && (std::abs(distance - first_distance_) > tolerance_ || stamp < since_))) {
    resting_ = false;
    if (moving || !std::isfinite(distance) || !std::isfinite(force) || !std::isfinite(stamp)) return std::nullopt;
  }
  if (!resting_) {
    resting_ = true;
    emitted_ = false;
    since_ = stamp;
    first_distance_ = distance;
    stamps_.clear();
    distances_.clear();
    forces_.clear();
  }
  stamps_.push_back(stamp);
  distances_.push_back(distance);
  forces_.push_back(force);
  if (emitted_ || stamp - since_ < settle_time_) return std::nullopt;
  emitted_ = true;
  ContactSample out{0.0, 0.0};
  std::size_t n = 0;
  for (std::size_t i = 0; i < stamps_.size(); ++i) {
    if (stamps_[i] < since_ + 0.5 * settle_time_) continue;
    out.distance += distances_[i];
    out.force += forces_[i];
    ++n;
  }
  out.distance /= static_cast<double>(n);  // n >= 1: this state is in the second half
  out.force /= static_cast<double>(n);
  return out;
}

namespace {
/// chi-square's 99 % quantile over its degrees of freedom (Wilson-Hilferty; within 2 % from 2 dof).
/// 99 %, not 95 %: a refuted finger error changes what the friction estimator believes, and the
/// belief refits at every update of a chain; at 95 % the right belief was refuted in one seed of ten
/// in each of bench_grasp's 0.1 mm worlds.
double chiSquare99PerDof(double dof) {
  const double h = 2.0 / (9.0 * dof);
  return std::pow(1.0 - h + 2.326 * std::sqrt(h), 3.0);
}

/// m: reported positions closer than this are one position (a few of the gripper's 0.01 % steps).
constexpr double kDistanceResolution = 1e-6;
/// m: the least sigma a reading of r weighs the mean with.
constexpr double kMinRadiusSigma = 1e-6;

/// The samples strictly between the floor and the saturation; `slope` when two of them lie at
/// different positions and forces 2 * min_force apart, so that they tell c.
std::vector<ContactSample> usable(const std::vector<ContactSample>& samples, double min_force, double max_force,
                                  bool* slope) {
  std::vector<ContactSample> in;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, near = lo, far = -lo;
  for (const ContactSample& s : samples) {
    if (!std::isfinite(s.distance) || !std::isfinite(s.force) || s.force <= min_force || s.force >= max_force) continue;
    in.push_back(s);
    lo = std::min(lo, s.force);
    hi = std::max(hi, s.force);
    near = std::min(near, s.distance);
    far = std::max(far, s.distance);
  }
  *slope = !in.empty() && hi - lo >= 2.0 * min_force && far - near > kDistanceResolution;
  return in;
}
}  // namespace

FingerContactFit fitFingerContact(const std::vector<ContactSample>& samples, double min_force, double max_force,
                                  double finger_sigma, const std::vector<std::vector<ContactSample>>& earlier) {
  FingerContactFit fit;
  // Grasp 0 is this one; each earlier grasp with rests gets its own intercept.
  std::vector<std::vector<ContactSample>> grasps(1);
  bool slope = false, any_slope = false;
  grasps[0] = usable(samples, min_force, max_force, &slope);
  any_slope = slope;
  for (const std::vector<ContactSample>& e : earlier) {
    std::vector<ContactSample> in = usable(e, min_force, max_force, &slope);
    if (!slope) continue;  // rests at one position say nothing about c
    any_slope = true;
    fit.earlier_samples += in.size();
    grasps.push_back(std::move(in));
  }
  fit.samples = grasps[0].size();
  if (grasps[0].empty() || !any_slope) {
    fit.message = formatNumber(fit.samples) + " settled grip(s) with a force between " + formatNumber(min_force) +
                  " and " + formatNumber(max_force) + " % (two at different positions and forces needed)";
    return fit;
  }
  // f_i = a_g - b d_i with a_g = d0_g / c, b = 1 / c: the finger error is in the force.
  const std::size_t n = fit.samples + fit.earlier_samples, k = grasps.size() + 1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, k);
  Eigen::VectorXd y(n);
  std::size_t row = 0;
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    for (const ContactSample& s : grasps[g]) {
      A(row, g) = 1.0;
      A(row, k - 1) = -s.distance;
      y(row++) = s.force;
    }
  }
  const Eigen::MatrixXd AtA = A.transpose() * A;
  const Eigen::VectorXd x = AtA.ldlt().solve(A.transpose() * y);
  const double b = x(k - 1), a = x(0);
  if (!(b > 0.0) || !std::isfinite(b)) {
    fit.message = "the force does not rise as the fingers close (" + formatNumber(n) + " grips)";
    return fit;
  }
  // The residuals in metres of finger error; they replace the believed error only when they refute it.
  const double dof = static_cast<double>(n) - static_cast<double>(k);
  const double s2 = dof > 0.0 ? (y - A * x).squaredNorm() / (b * b) / dof : 0.0;
  const double believed = finger_sigma * finger_sigma;
  const double var = dof > 0.0 && s2 > believed * chiSquare99PerDof(dof) ? s2 : believed;
  const Eigen::MatrixXd cov = var * b * b * AtA.inverse();  // of (a_g, b), in % and % per m
  const double ga = 1.0 / b, gb = -a / (b * b);              // d0 = a / b
  fit.valid = true;
  fit.d0 = a / b;
  fit.compliance = 1.0 / b;
  fit.noise = std::sqrt(var);
  fit.sigma = std::sqrt(std::max(0.0, ga * ga * cov(0, 0) + 2.0 * ga * gb * cov(0, k - 1) + gb * gb * cov(k - 1, k - 1)));
  fit.message = "force rises at " + formatNumber(fit.d0) + " +- " + formatNumber(fit.sigma) + " m over " +
                formatNumber(fit.samples) + " grips";
  if (fit.earlier_samples > 0)
    fit.message += " (the pads' compliance also from " + formatNumber(fit.earlier_samples) + " of earlier grasps)";
  if (var > believed) fit.message += ", a finger error of " + formatNumber(fit.noise) + " m in the residuals";
  return fit;
}

void GraspBeliefConfig::validate() const {
  require(std::isfinite(radius) && radius > 0.0, "radius must be > 0");
  require(std::isfinite(d0) && d0 > 0.0, "d0 must be > 0");
  require(std::isfinite(max_radius_sigma) && max_radius_sigma > 0.0, "max_radius_sigma must be > 0");
  require(std::isfinite(max_d0_sigma) && max_d0_sigma > 0.0, "max_d0_sigma must be > 0");
  require(std::isfinite(disagreement) && disagreement >= 0.0, "disagreement must be >= 0");
  require(std::isfinite(regrasp) && regrasp > 0.0, "regrasp must be > 0");
  require(std::isfinite(radius_hold) && radius_hold >= 0.0, "radius_hold must be >= 0");
  require(std::isfinite(min_force) && min_force >= 0.0 && max_force > min_force && max_force <= 100.0,
          "0 <= min_force < max_force <= 100 needed");
  require(std::isfinite(finger_sigma) && finger_sigma >= 0.0, "finger_sigma must be >= 0");
  require(max_samples >= 2, "max_samples must be >= 2");
}

GraspState::GraspState()
    : measured_radius(std::numeric_limits<double>::quiet_NaN()), measured_d0(std::numeric_limits<double>::quiet_NaN()) {}

ToolParameters GraspState::applied(ToolParameters tool) const {
  tool.radius = radius;
  tool.d0 = d0;
  return tool;
}

GraspBelief::GraspBelief(const GraspBeliefConfig& config) : config_(config) {
  config_.validate();
  radius_note_ = "r: not measured yet";
  update();
}

bool GraspBelief::observeRadius(const GraspOffsetReading& reading) {
  const GraspState before = state_;
  note_.clear();
  warns_ = false;
  if (!reading.measured || !std::isfinite(reading.radius) || !(reading.sigma >= 0.0)) {
    radius_note_ = "r: not measured (" + reading.message + "): " +
                   (have_radius_ ? "the last measurement stays" : "the configured tool/radius stays");
    note_ = radius_note_;
    warns_ = true;
  } else if (reading.sigma > config_.max_radius_sigma) {
    radius_note_ = "r: " + formatNumber(reading.radius) + " +- " + formatNumber(reading.sigma) +
                   " m is less certain than max_radius_sigma " + formatNumber(config_.max_radius_sigma) + " m: not used";
    note_ = radius_note_;
    warns_ = true;
  } else {
    combineRadius(reading);
    radius_note_.clear();
  }
  update();
  if (!state_.sameAs(before) && note_.empty()) note_ = state_.message;
  return !state_.sameAs(before);
}

void GraspBelief::combineRadius(const GraspOffsetReading& reading) {
  if (have_radius_) {
    const double joint = std::hypot(reading.sigma, radius_sigma_);
    if (std::abs(reading.radius - radius_) > config_.regrasp * joint) {
      // A new grasp: its r starts from this reading; the old place's rests keep telling c only.
      if (!contacts_.empty()) {
        note_ = "the grasp moved (r " + formatNumber(radius_) + " -> " + formatNumber(reading.radius) +
                " m): the gripper's force samples of the old place no longer give d0";
        earlier_.push_back(std::move(contacts_));
        contacts_.clear();
      }
      have_radius_ = false;
    }
  }
  if (!have_radius_) {
    weight_sum_ = weighted_radius_ = weighted_sigma_ = 0.0;
    readings_ = 0;
  }
  // Weighted by each reading's sigma (a micron at least: a reading claiming none still weighs
  // finitely); the errors common to all readings stay, so the mean keeps their (weighted) sigma.
  const double floor_sigma = std::max(reading.sigma, kMinRadiusSigma);
  const double w = 1.0 / (floor_sigma * floor_sigma);
  weight_sum_ += w;
  weighted_radius_ += w * reading.radius;
  weighted_sigma_ += w * reading.sigma;
  ++readings_;
  const double mean = weighted_radius_ / weight_sum_, sigma = weighted_sigma_ / weight_sum_;
  if (!have_radius_ || std::abs(mean - radius_) > config_.radius_hold * sigma) radius_ = mean;
  radius_sigma_ = sigma;
  have_radius_ = true;
}

bool GraspBelief::addContacts(const std::vector<ContactSample>& samples) {
  const GraspState before = state_;
  note_.clear();
  warns_ = false;
  for (const ContactSample& s : samples) {
    if (s.force > 0.0) any_force_ = true;
    contacts_.push_back(s);
  }
  // The most recent max_samples in all: the earliest grasps' rests go first, then this grasp's.
  std::size_t kept = contacts_.size();
  for (const std::vector<ContactSample>& e : earlier_) kept += e.size();
  while (kept > config_.max_samples) {
    std::vector<ContactSample>& oldest = earlier_.empty() ? contacts_ : earlier_.front();
    const std::size_t drop = std::min(oldest.size(), kept - config_.max_samples);
    oldest.erase(oldest.begin(), oldest.begin() + static_cast<std::ptrdiff_t>(drop));
    kept -= drop;
    if (!earlier_.empty() && earlier_.front().empty()) earlier_.erase(earlier_.begin());
  }
  update();
  if (!state_.sameAs(before)) {
    note_ = state_.message;
  } else if (!any_force_ && !contacts_.empty()) {
    note_ = "d0: the gripper reports no force at its grips: the configured tool/d0 stays";
    warns_ = true;
  }
  return !state_.sameAs(before);
}

void GraspBelief::update() {
  GraspState s;
  s.radius = config_.radius;
  s.d0 = config_.d0;
  std::string r_msg = radius_note_, d_msg;
  if (have_radius_) {
    s.measured_radius = radius_;
    s.radius_readings = readings_;
    if (std::abs(radius_ - config_.radius) > config_.disagreement * radius_sigma_) {
      s.radius = radius_;
      s.radius_sigma = radius_sigma_;
      s.radius_measured = true;
      r_msg = "r " + formatNumber(radius_) + " +- " + formatNumber(radius_sigma_) +
              " m measured (the tag, " + formatNumber(readings_) + " reading(s)), the configured " + formatNumber(config_.radius) + " m is off";
    } else if (r_msg.empty()) {
      r_msg = "r " + formatNumber(radius_) + " +- " + formatNumber(radius_sigma_) + " m measured (" +
              formatNumber(readings_) + " reading(s)) agrees with the configured " + formatNumber(config_.radius) + " m";
    }
  }
  const FingerContactFit fit =
      fitFingerContact(contacts_, config_.min_force, config_.max_force, config_.finger_sigma, earlier_);
  if (fit.valid && fit.noise > config_.finger_sigma) s.finger_sigma = fit.noise;
  if (!any_force_ && !contacts_.empty()) {
    d_msg = "d0: the gripper reports no force at its grips: the configured tool/d0 stays";
  } else if (!fit.valid) {
    d_msg = "d0: not measured yet (" + fit.message + ")";
  } else if (fit.sigma > config_.max_d0_sigma) {
    d_msg = "d0: " + fit.message + ", less certain than max_d0_sigma " + formatNumber(config_.max_d0_sigma) +
            " m: not used";
  } else {
    s.measured_d0 = fit.d0;
    if (std::abs(fit.d0 - config_.d0) > config_.disagreement * fit.sigma) {
      s.d0 = fit.d0;
      s.d0_sigma = fit.sigma;
      s.d0_measured = true;
      d_msg = "d0 " + formatNumber(fit.d0) + " +- " + formatNumber(fit.sigma) + " m measured (" + fit.message +
              "), the configured " + formatNumber(config_.d0) + " m is off";
    } else {
      d_msg = "d0 " + formatNumber(fit.d0) + " +- " + formatNumber(fit.sigma) + " m measured agrees with the configured " +
              formatNumber(config_.d0) + " m";
    }
  }
  s.message = r_msg + "; " + d_msg;
  state_ = s;
}

}  // namespace baxter_pivoting
