// Stage 1's timing in a late-running command loop: see stage1_timing.h.
#include "baxter_pivoting/execution/stage1_timing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {

double advanceStage1Clock(const Stage1Profile& profile, double clock, double now, double allowance) {
  validation::requireFinite(clock, "stage-1 clock");
  validation::requireFinite(now, "stage-1 time");
  validation::requirePositive(allowance, "stage-1 clock allowance");
  if (now <= clock) return clock;
  if (now - clock <= allowance || profile.ramp_time <= 0.0) return now;
  // Lagging: the scale step the ramp itself may take in `allowance`, and the time at which the
  // scale has grown by that much (the cosine's inverse). Past the ramp nothing changes any more.
  const double next = profile.scaleAt(clock) + profile.peakScaleRate() * allowance;
  if (next >= 1.0) return now;
  const double at = profile.timeAtScale(next);
  // The ramp is nowhere steeper than its peak, so `at` is at least one allowance on (up to rounding).
  return std::min(now, std::max(clock + allowance, at));
}

Stage1Timing::Stage1Timing(const Stage1Profile& profile, double release_at, double allowance, double max_hold,
                           double stretch_only_until)
    : profile_(profile),
      release_at_(release_at),
      allowance_(allowance),
      max_hold_(max_hold),
      stretch_only_until_(stretch_only_until),
      cruise_start_(std::numeric_limits<double>::quiet_NaN()) {
  validation::requireFinite(profile.ramp_time, "stage-1 ramp time");
  validation::requireFinite(profile.cruise_time, "stage-1 cruise time");
  validation::require(profile.ramp_time >= 0.0 && profile.cruise_time >= 0.0, "stage-1 ramp and cruise must be >= 0");
  validation::requireFinite(release_at, "stage-1 release time");
  validation::requirePositive(allowance, "stage-1 clock allowance");
  validation::requirePositive(max_hold, "stage-1 command hold time");
  validation::requireFinite(stretch_only_until, "stage-1 stretch-only time");
}

Stage1Timing::Cycle Stage1Timing::advance(double now) {
  validation::requireFinite(now, "stage-1 time");
  if (started_ && now < last_) throw std::invalid_argument("stage-1 time went backwards");
  const double gap = started_ ? now - last_ : std::max(0.0, now);
  started_ = true;
  last_ = now;
  // The arm moved on the last command until now (or until the robot's command timeout stopped it).
  travel_ += commanded_ * std::min(gap, max_hold_);
  largest_gap_ = std::max(largest_gap_, gap);
  if (gap > allowance_) ++late_cycles_;
  const double step = std::min(gap, allowance_);
  if (gap > 0.0) {
    clock_ = clock_ < stretch_only_until_ ? std::min(now, clock_ + step)
                                          : advanceStage1Clock(profile_, clock_, now, step);
  }
  if (std::isnan(cruise_start_) && clock_ >= profile_.ramp_time) cruise_start_ = now;

  // The stop the travel predicts: the rest of the ramp on time, then what is left of the planned
  // travel at full speed (nothing, when a stretched ramp already went farther).
  const double ramp_end = profile_.ramp_time;
  const double ramp_left = std::max(0.0, ramp_end - clock_);
  const double ramp_travel_left = profile_.travelAt(ramp_end) - profile_.travelAt(std::min(clock_, ramp_end));
  const double cruise_left = plannedTravel() - travel_ - ramp_travel_left;
  const double predicted_stop = now + ramp_left + std::max(0.0, cruise_left);

  Cycle c;
  if (!released_ && release_at_ < 0.0 && now >= predicted_stop + release_at_) {
    // On time this is the predicted stop; late, the fingers' lead time wins (they move in real time).
    c.release = true;
    released_ = true;
    stop_no_earlier_ = now - release_at_;
  }
  // At least one command at the full velocity before the stop (the cruise began at an earlier cycle).
  const bool full_speed = cruise_start_ < now;
  // Within half a cycle of the planned travel: stopping now is nearer it than one more command.
  const bool travelled = cruise_left <= 0.5 * step;
  c.stop = full_speed && (released_ ? now >= stop_no_earlier_ - 0.5 * step : travelled);
  c.scale = c.stop ? 0.0 : profile_.scaleAt(clock_);
  commanded_ = c.scale;
  return c;
}

}  // namespace baxter_pivoting
