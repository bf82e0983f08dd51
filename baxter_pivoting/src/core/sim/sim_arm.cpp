// Simulated limb joint controller (see sim_arm.h).
#include "baxter_pivoting/sim/sim_arm.h"
#include "baxter_pivoting/util/format.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace baxter_pivoting {

void SimArmConfig::validate() const {
  if (names.empty()) throw std::invalid_argument("arm: no joints");
  if (limits.size() != names.size() || max_acceleration.size() != names.size())
    throw std::invalid_argument("arm: names, limits and max_acceleration must have the same length");
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!std::isfinite(max_acceleration[i]) || max_acceleration[i] <= 0.0)
      throw std::invalid_argument("arm: max_acceleration of " + names[i] + " must be finite and > 0");
  if (!std::isfinite(command_timeout) || command_timeout <= 0.0)
    throw std::invalid_argument("arm: command_timeout must be > 0");
  if (!(speed_ratio >= 0.0 && speed_ratio <= 1.0)) throw std::invalid_argument("arm: speed_ratio must be in [0, 1]");
  if (!std::isfinite(position_acceleration) || position_acceleration <= 0.0)
    throw std::invalid_argument("arm: position_acceleration must be finite and > 0");
  if (!std::isfinite(velocity_error_sigma) || velocity_error_sigma < 0.0)
    throw std::invalid_argument("arm: velocity_error_sigma must be >= 0");
  if (!std::isfinite(joint_damping) || joint_damping < 0.0)
    throw std::invalid_argument("arm: joint_damping must be finite and >= 0");
  if (!std::isfinite(gravity_suppress_window) || gravity_suppress_window <= 0.0)
    throw std::invalid_argument("arm: gravity_suppress_window must be finite and > 0");
}

SimArm::SimArm(const SimArmConfig& config, const Eigen::VectorXd& q0) : config_(config), rng_(config.seed) {
  config_.validate();
  const int n = static_cast<int>(config_.names.size());
  if (q0.size() != n) throw std::invalid_argument("arm: start position has the wrong length");
  if (!q0.allFinite()) throw std::invalid_argument("arm: start position is not finite");
  q_ = q0;
  for (int i = 0; i < n; ++i) q_[i] = std::min(std::max(q_[i], config_.limits[i].lower), config_.limits[i].upper);
  qd_ = qdd_ = tau_ = Eigen::VectorXd::Zero(n);
  target_ = q_;
}

void SimArm::attachDynamics(const ArmDynamics* dynamics, const Eigen::Vector3d& gravity) {
  if (!dynamics) throw std::invalid_argument("arm: no dynamics model");
  if (dynamics->jointNames() != config_.names)
    throw std::invalid_argument("arm: the dynamics model's joints are not this arm's");
  if (!gravity.allFinite()) throw std::invalid_argument("arm: gravity is not finite");
  dynamics_ = dynamics;
  gravity_ = gravity;
  efforts_ = dynamics->kinematics().efforts();
}

void SimArm::suppressGravityCompensation(double now) { last_suppress_ = std::max(last_suppress_, now); }

void SimArm::holdHere() {
  mode_ = kPositionMode;
  raw_ = false;
  stopping_ = false;
  target_ = q_;
  tau_.setZero();
}

std::string SimArm::jointIndices(const std::vector<std::string>& names, const std::vector<double>& values,
                                 std::vector<int>* index) const {
  if (names.empty()) return "no joint names";
  if (names.size() != values.size())
    return formatNumber(names.size()) + " names but " + formatNumber(values.size()) + " values";
  std::set<std::string> seen;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto it = std::find(config_.names.begin(), config_.names.end(), names[k]);
    if (it == config_.names.end()) return "unknown joint '" + names[k] + "' for this limb";
    if (!seen.insert(names[k]).second) return "joint '" + names[k] + "' named twice";
    if (!std::isfinite(values[k])) return "value for '" + names[k] + "' is not finite";
    index->push_back(static_cast<int>(it - config_.names.begin()));
  }
  return "";
}

void SimArm::takeTorques(const std::vector<int>& index, const std::vector<double>& values) {
  // As on the robot: joints not named get no torque of the user's (gravity compensation still
  // holds them); the rest are clamped to the URDF effort limits.
  tau_.setZero();
  for (std::size_t k = 0; k < index.size(); ++k) {
    const double e = efforts_[index[k]];
    tau_[index[k]] = std::min(std::max(values[k], -e), e);
  }
}

void SimArm::takeVelocities(const std::vector<int>& index, const std::vector<double>& values) {
  if (!(mode_ == kVelocityMode && !stopping_)) {
    // A new velocity session: its actuation error is drawn once, like a miscalibrated speed.
    std::normal_distribution<double> noise(0.0, 1.0);
    velocity_scale_ = config_.velocity_error_sigma > 0.0 ? 1.0 + config_.velocity_error_sigma * noise(rng_) : 1.0;
  }
  // Joints not named stop; named ones take the new velocity.
  target_.setZero();
  for (std::size_t k = 0; k < index.size(); ++k) target_[index[k]] = values[k];
}

void SimArm::takePositions(const std::vector<int>& index, const std::vector<double>& values) {
  // Joints not named keep their target (or hold where they are after a mode change).
  if (mode_ != kPositionMode || stopping_) target_ = q_;
  for (std::size_t k = 0; k < index.size(); ++k) {
    const JointLimits& lim = config_.limits[index[k]];
    target_[index[k]] = std::min(std::max(values[k], lim.lower), lim.upper);
  }
}

std::string SimArm::command(int mode, const std::vector<std::string>& names, const std::vector<double>& values,
                            double now) {
  if (mode != kPositionMode && mode != kVelocityMode && mode != kTorqueMode && mode != kRawPositionMode)
    return "unknown mode " + formatNumber(mode);
  if (mode == kTorqueMode && !dynamics_) return "TORQUE_MODE needs a dynamics model, and this limb has none";
  std::vector<int> index;
  const std::string problem = jointIndices(names, values, &index);
  if (!problem.empty()) return problem;
  if (mode == kTorqueMode) {
    takeTorques(index, values);
  } else if (mode == kVelocityMode) {
    takeVelocities(index, values);
  } else {
    takePositions(index, values);
  }
  mode_ = mode == kRawPositionMode ? kPositionMode : mode;
  raw_ = mode == kRawPositionMode;
  stopping_ = false;
  last_command_ = now;
  return "";
}

bool SimArm::setCommandTimeout(double seconds) {
  if (!std::isfinite(seconds) || seconds <= 0.0) return false;
  config_.command_timeout = seconds;
  return true;
}

bool SimArm::setSpeedRatio(double ratio) {
  if (!(ratio >= 0.0 && ratio <= 1.0)) return false;
  config_.speed_ratio = ratio;
  return true;
}

double SimArm::accelerationLimit(int i) const {
  // Position mode moves smoothly (a gentle interpolation); velocity mode, raw position mode and
  // the stop after a timeout use what the joint can do.
  const bool smoothed = mode_ == kPositionMode && !raw_ && !stopping_;
  return smoothed ? std::min(config_.max_acceleration[i], config_.position_acceleration) : config_.max_acceleration[i];
}

double SimArm::desiredVelocity(int i, double a_max, double dt) const {
  if (stopping_) return 0.0;
  const JointLimits& lim = config_.limits[i];
  if (mode_ == kVelocityMode) return std::min(std::max(target_[i] * velocity_scale_, -lim.velocity), lim.velocity);
  // Near time-optimal approach under the acceleration limit, capped by the speed ratio. The
  // braking curve uses 80 % of the limit so that the discrete steps never overshoot.
  const double e = target_[i] - q_[i];
  const double v_cap = lim.velocity * config_.speed_ratio;
  return std::copysign(std::min({v_cap, std::sqrt(2.0 * 0.8 * a_max * std::abs(e)), std::abs(e) / dt}), e);
}

void SimArm::step(double dt, double now, bool enabled) {
  if (!enabled) {
    qd_.setZero();
    qdd_.setZero();
    holdHere();  // no lunge back to an old goal after re-enabling
    return;
  }
  // Baxter's command timeout ends velocity and torque mode alike: the arm stops at what its joints
  // can do and holds where it came to rest. (The SDK's changelog says the robot may disable
  // instead; the sim follows the wiki's Arm_Control_Modes, back to position mode.)
  if (velocityCommandStale(now) || torqueCommandStale(now)) stopping_ = true;
  if (mode_ == kTorqueMode && !stopping_) {
    stepTorque(dt, now);
    return;
  }
  const int n = static_cast<int>(q_.size());
  bool at_rest = true;
  for (int i = 0; i < n; ++i) {
    const JointLimits& lim = config_.limits[i];
    const double a_max = accelerationLimit(i);
    const double v_des = desiredVelocity(i, a_max, dt);
    const double dv = std::min(std::max(v_des - qd_[i], -a_max * dt), a_max * dt);
    const double v_new = qd_[i] + dv;
    double q_new = q_[i] + 0.5 * (qd_[i] + v_new) * dt;
    double v_end = v_new;
    if (mode_ == kPositionMode && !stopping_) {
      const double e = target_[i] - q_[i];
      // Arrived (or stepped across the target): settle exactly there.
      if ((target_[i] - q_new) * e <= 0.0 && std::abs(v_new) <= a_max * dt * 2.0 + 1e-12) {
        q_new = target_[i];
        v_end = 0.0;
      }
    }
    if (q_new > lim.upper) {
      q_new = lim.upper;
      v_end = std::min(v_end, 0.0);
    } else if (q_new < lim.lower) {
      q_new = lim.lower;
      v_end = std::max(v_end, 0.0);
    }
    qdd_[i] = (v_end - qd_[i]) / dt;
    qd_[i] = v_end;
    q_[i] = q_new;
    at_rest = at_rest && v_end == 0.0;
  }
  if (stopping_ && at_rest) holdHere();  // as on the robot: back to position mode, holding here
}

void SimArm::stepTorque(double dt, double now) {
  // The robot adds its gravity model's torques to the user's (wiki Gravity_Compensation) unless
  // suppressed; the sim's model is the same ArmDynamics, so compensation cancels gravity exactly.
  // The held tool's weight is left out: the compensation is taken to cover it.
  const bool compensated = gravityCompensated(now);
  // h = C(q, qd) qd + g(q) - g_comp(q): with compensation, inverse dynamics without gravity.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q_.size());
  const Eigen::Vector3d gravity = compensated ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : gravity_;
  const Eigen::VectorXd h = dynamics_->inverseDynamics(q_, qd_, zero, gravity);
  const Eigen::MatrixXd m = dynamics_->massMatrix(q_);
  // Implicit in the damping: (M + dt b) qd' = M qd + dt (tau - h). The wrist's light links
  // (M/b of a few ms) would make explicit damping ring at 1 kHz; this is stable for any dt.
  Eigen::MatrixXd a = m;
  a.diagonal().array() += dt * config_.joint_damping;
  const Eigen::VectorXd rhs = m * qd_ + dt * (tau_ - h);
  const int n = static_cast<int>(q_.size());
  // Joint limits act inside the joint, between its two links: a joint at a hard stop (or at its
  // velocity limit) gets the velocity the limit sets, and the others are solved with that joint's
  // velocity prescribed, so the stop's reaction stays internal. Clamping each joint after an
  // unconstrained solve instead would let w2's torque against its stop spin the forearm forever.
  std::vector<bool> locked(static_cast<std::size_t>(n), false);
  // The position limit a joint arrives at this step (NaN: none).
  std::vector<double> stop_at(static_cast<std::size_t>(n), std::numeric_limits<double>::quiet_NaN());
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  for (int pass = 0; pass <= n; ++pass) {
    std::vector<int> free;
    for (int i = 0; i < n; ++i)
      if (!locked[static_cast<std::size_t>(i)]) free.push_back(i);
    if (free.empty()) break;
    const int nf = static_cast<int>(free.size());
    Eigen::MatrixXd aff(nf, nf);
    Eigen::VectorXd bf(nf);
    for (int r = 0; r < nf; ++r) {
      bf[r] = rhs[free[r]];
      for (int c = 0; c < n; ++c)
        if (locked[static_cast<std::size_t>(c)]) bf[r] -= a(free[r], c) * v[c];
      for (int c = 0; c < nf; ++c) aff(r, c) = a(free[r], free[c]);
    }
    const Eigen::VectorXd vf = aff.ldlt().solve(bf);
    bool changed = false;
    for (int r = 0; r < nf; ++r) {
      const int i = free[r];
      const JointLimits& lim = config_.limits[i];
      v[i] = vf[r];
      const double q_next = q_[i] + 0.5 * (qd_[i] + v[i]) * dt;
      double prescribed = v[i];
      if ((q_next > lim.upper && v[i] > 0.0) || (q_next < lim.lower && v[i] < 0.0)) {
        prescribed = 0.0;  // an inelastic stop
        stop_at[static_cast<std::size_t>(i)] = v[i] > 0.0 ? lim.upper : lim.lower;
      } else if (std::abs(v[i]) > lim.velocity) {
        prescribed = std::copysign(lim.velocity, v[i]);
      } else {
        continue;
      }
      locked[static_cast<std::size_t>(i)] = true;
      v[i] = prescribed;
      changed = true;
    }
    if (!changed) break;
  }
  for (int i = 0; i < n; ++i) {
    const JointLimits& lim = config_.limits[i];
    const double v_end = v[i];
    double q_new = q_[i] + 0.5 * (qd_[i] + v_end) * dt;
    // A joint headed across its limit this step lands on it (from rest it would otherwise stop
    // short by up to a dt^2 / 2).
    if (!std::isnan(stop_at[static_cast<std::size_t>(i)])) q_new = stop_at[static_cast<std::size_t>(i)];
    q_new = std::min(std::max(q_new, lim.lower), lim.upper);
    qdd_[i] = (v_end - qd_[i]) / dt;
    qd_[i] = v_end;
    q_[i] = q_new;
  }
}

}  // namespace baxter_pivoting
