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

FingerContactFit fitFingerContact(const std::vector<ContactSample>& samples, double min_force, double max_force,
                                  double finger_sigma) {
  FingerContactFit fit;
  std::vector<ContactSample> in;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const ContactSample& s : samples) {
    if (!std::isfinite(s.distance) || !std::isfinite(s.force) || s.force <= min_force || s.force >= max_force) continue;
    in.push_back(s);
    lo = std::min(lo, s.force);
    hi = std::max(hi, s.force);
  }
  fit.samples = in.size();
  if (in.size() < 2 || hi - lo < 2.0 * min_force) {
    fit.message = formatNumber(in.size()) + " settled grip(s) with a force between " + formatNumber(min_force) +
                  " and " + formatNumber(max_force) + " % (two at different forces needed)";
    return fit;
  }
  // d_i = d0 - c f_i: the finger error is in the position.
  Eigen::MatrixXd A(in.size(), 2);
  Eigen::VectorXd b(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    A(i, 0) = 1.0;
    A(i, 1) = -in[i].force;
    b(i) = in[i].distance;
  }
  const Eigen::Matrix2d AtA = A.transpose() * A;
  const Eigen::Vector2d x = AtA.ldlt().solve(A.transpose() * b);
  const Eigen::VectorXd res = b - A * x;
  const double dof = static_cast<double>(in.size()) - 2.0;
  const double s2 = dof > 0.0 ? res.squaredNorm() / dof : 0.0;
  const double var = std::max(s2, finger_sigma * finger_sigma);
  const Eigen::Matrix2d cov = var * AtA.inverse();
  if (!(x(1) > 0.0)) {
    fit.message = "the force does not rise as the fingers close (" + formatNumber(in.size()) + " grips)";
    return fit;
  }
  fit.valid = true;
  fit.d0 = x(0);
  fit.compliance = x(1);
  fit.sigma = std::sqrt(cov(0, 0));
  fit.message = "force rises at " + formatNumber(fit.d0) + " +- " + formatNumber(fit.sigma) + " m over " +
                formatNumber(in.size()) + " grips";
  return fit;
}

void GraspBeliefConfig::validate() const {
  require(std::isfinite(radius) && radius > 0.0, "radius must be > 0");
  require(std::isfinite(d0) && d0 > 0.0, "d0 must be > 0");
  require(std::isfinite(max_radius_sigma) && max_radius_sigma > 0.0, "max_radius_sigma must be > 0");
  require(std::isfinite(max_d0_sigma) && max_d0_sigma > 0.0, "max_d0_sigma must be > 0");
  require(std::isfinite(disagreement) && disagreement >= 0.0, "disagreement must be >= 0");
  require(std::isfinite(regrasp) && regrasp > 0.0, "regrasp must be > 0");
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

bool GraspBelief::observeRadius(const RadiusReading& reading) {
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
    if (have_radius_) {
      const double joint = std::hypot(reading.sigma, radius_sigma_);
      if (std::abs(reading.radius - radius_) > config_.regrasp * joint && !contacts_.empty()) {
        note_ = "the grasp moved (r " + formatNumber(radius_) + " -> " + formatNumber(reading.radius) +
                " m): the gripper's force samples of the old place dropped";
        contacts_.clear();
      }
    }
    have_radius_ = true;
    radius_ = reading.radius;
    radius_sigma_ = reading.sigma;
    radius_note_.clear();
  }
  update();
  if (!state_.sameAs(before) && note_.empty()) note_ = state_.message;
  return !state_.sameAs(before);
}

bool GraspBelief::addContacts(const std::vector<ContactSample>& samples) {
  const GraspState before = state_;
  note_.clear();
  warns_ = false;
  for (const ContactSample& s : samples) {
    if (s.force > 0.0) any_force_ = true;
    contacts_.push_back(s);
  }
  if (contacts_.size() > config_.max_samples)
    contacts_.erase(contacts_.begin(), contacts_.end() - static_cast<std::ptrdiff_t>(config_.max_samples));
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
    if (std::abs(radius_ - config_.radius) > config_.disagreement * radius_sigma_) {
      s.radius = radius_;
      s.radius_sigma = radius_sigma_;
      s.radius_measured = true;
      r_msg = "r " + formatNumber(radius_) + " +- " + formatNumber(radius_sigma_) +
              " m measured (the tag), the configured " + formatNumber(config_.radius) + " m is off";
    } else if (r_msg.empty()) {
      r_msg = "r " + formatNumber(radius_) + " +- " + formatNumber(radius_sigma_) +
              " m measured agrees with the configured " + formatNumber(config_.radius) + " m";
    }
  }
  const FingerContactFit fit = fitFingerContact(contacts_, config_.min_force, config_.max_force, config_.finger_sigma);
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
