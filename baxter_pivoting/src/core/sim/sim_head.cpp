// Simulated head (see sim_head.h).
#include "baxter_pivoting/sim/sim_head.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {
namespace {

void require(bool ok, const std::string& what) { validation::require(ok, what, "head"); }

}  // namespace

void SimHeadConfig::validate() const {
  require(std::isfinite(lower) && std::isfinite(upper) && lower < upper, "lower must be < upper");
  require(std::isfinite(max_velocity) && max_velocity > 0.0, "max_velocity must be > 0");
  require(std::isfinite(max_acceleration) && max_acceleration > 0.0, "max_acceleration must be > 0");
  require(std::isfinite(nod_duration) && nod_duration > 0.0, "nod_duration must be > 0");
  require(std::isfinite(start_pan) && start_pan >= lower && start_pan <= upper, "start_pan must be within the limits");
}

SimHead::SimHead(const SimHeadConfig& config) : config_(config), pan_(config.start_pan), target_(config.start_pan) {
  config_.validate();
}

std::string SimHead::commandPan(double target, double speed_ratio, int enable_pan_request) {
  if (!std::isfinite(target)) return "target must be finite";
  if (!(speed_ratio >= 0.0 && speed_ratio <= 1.0))
    return "speed_ratio " + formatNumber(speed_ratio) + " is outside [0, 1]";
  if (enable_pan_request != kPanDisable && enable_pan_request != kPanEnable && enable_pan_request != kPanVoid)
    return "enable_pan_request " + formatNumber(enable_pan_request) + " is not 0, 1 or 2";
  if (enable_pan_request == kPanDisable) pan_enabled_ = false;
  if (enable_pan_request == kPanEnable) pan_enabled_ = true;
  target_ = std::min(std::max(target, config_.lower), config_.upper);
  speed_ratio_ = speed_ratio;
  return "";
}

void SimHead::commandNod(bool nod, double now) {
  (void)now;
  if (nod && !nodding()) nod_requested_ = true;
}

void SimHead::step(double dt, double now, bool enabled) {
  if (!enabled) {
    // As the arms: no lunge towards an old goal after re-enabling; a nod under way ends.
    velocity_ = 0.0;
    target_ = pan_;
    nod_requested_ = false;
    nod_end_ = -1.0;
    return;
  }
  if (nod_requested_) {
    nod_end_ = now + config_.nod_duration;
    nod_requested_ = false;
  } else if (nod_end_ >= 0.0 && now >= nod_end_) {
    nod_end_ = -1.0;
  }
  if (!pan_enabled_) {
    velocity_ = 0.0;
    return;
  }
  // Time-optimal approach under the acceleration limit, capped by the commanded speed; the braking
  // curve uses 80 % of the limit so that discrete steps do not overshoot (as SimArm's position mode).
  const double a = config_.max_acceleration;
  const double e = target_ - pan_;
  const double v_cap = config_.max_velocity * speed_ratio_;
  const double v_des = std::copysign(std::min({v_cap, std::sqrt(2.0 * 0.8 * a * std::abs(e)), std::abs(e) / dt}), e);
  const double v_new = velocity_ + std::min(std::max(v_des - velocity_, -a * dt), a * dt);
  double p_new = pan_ + 0.5 * (velocity_ + v_new) * dt;
  double v_end = v_new;
  if ((target_ - p_new) * e <= 0.0 && std::abs(v_new) <= a * dt * 2.0 + 1e-12) {
    p_new = target_;  // arrived (or stepped across): settle exactly there
    v_end = 0.0;
  }
  p_new = std::min(std::max(p_new, config_.lower), config_.upper);
  pan_ = p_new;
  velocity_ = v_end;
}

}  // namespace baxter_pivoting
