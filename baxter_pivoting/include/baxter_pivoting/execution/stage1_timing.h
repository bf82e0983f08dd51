// Stage 1's timing in a command loop that may run late (a loaded machine: cycles 4-9 ms apart at
// 800 Hz, or stalls of tens of ms), without ROS.
//
// The arm holds each velocity command until the next. A late cycle therefore leaves two bad
// choices for the ramp: command the velocity the ramp has reached by now (a step the joints take
// at their acceleration limits: a jolt the closed grip may not hold), or carry on from where the
// ramp was (the ramp stretches in time while the arm keeps moving, so it travels farther than
// planned: towards the joint limits, and past a reach's target pose). This keeps the velocity steps
// no larger than the ramp's own and the travel what was planned:
//  - the profile's clock catches up with the time lost only as fast as a velocity step no larger
//    than the ramp's steepest allows (advanceStage1Clock): at once near the ramp's ends and in the
//    cruise, hardly at mid-ramp;
//  - the stop comes when the commanded travel reaches the planned one (the cruise shortens by what a
//    stretched ramp travelled too far, and lengthens by what a lagging one fell short), and the
//    fingers' command goes out the planned lead time before that stop; once it has gone, the stop
//    keeps that lead time (the fingers move in real time), and never comes before the full velocity.
#pragma once

#include "baxter_pivoting/execution/stage1_profile.h"

namespace baxter_pivoting {

/// The time at which to evaluate `profile` next, from its last value `clock`, the time `now` since
/// stage 1 started, and `allowance` (s, > 0), the step one cycle may take (the time since the last
/// cycle, capped at a few command periods). Never ahead of `now`; within the allowance it follows
/// `now`. Lagging, it catches up as far as a scale step of at most the ramp's steepest over
/// `allowance` (Stage1Profile::peakScaleRate() times `allowance`) allows. Throws
/// std::invalid_argument on non-finite input or allowance <= 0.
double advanceStage1Clock(const Stage1Profile& profile, double clock, double now, double allowance);

class Stage1Timing {
 public:
  /// `release_at`: when the fingers' command goes out, s relative to the stop (negative: before it;
  /// >= 0: after stage 1, not this class's business). `allowance`: the clock step one cycle may take
  /// (s, > 0). `max_hold`: how long the arm keeps moving on a command with no newer one (the robot's
  /// command timeout, s > 0). `stretch_only_until`: profile time before which the clock does not
  /// catch up (a reach's approach still runs into the ramp there, its own acceleration added).
  /// Throws std::invalid_argument on bad input.
  Stage1Timing(const Stage1Profile& profile, double release_at, double allowance, double max_hold,
               double stretch_only_until = 0.0);

  struct Cycle {
    double scale = 0.0;    ///< of the full velocity, to command now (0 when stopping)
    bool release = false;  ///< send the fingers' command now (once)
    bool stop = false;     ///< stage 1 is over: stop now
  };
  /// One cycle at `now` (s since the first command, non-decreasing). Throws std::invalid_argument
  /// on a non-finite or decreasing `now`.
  Cycle advance(double now);

  double clock() const { return clock_; }
  /// s at full speed the commands so far moved the arm (each held until the next, at most max_hold).
  double travel() const { return travel_; }
  double plannedTravel() const { return profile_.travelAt(profile_.stopTime()); }
  /// Real time (s since the start) the clock reached the full velocity; NaN before.
  double cruiseStart() const { return cruise_start_; }
  /// Cycles whose gap exceeded the allowance, and the largest gap (s).
  int lateCycles() const { return late_cycles_; }
  double largestGap() const { return largest_gap_; }

 private:
  Stage1Profile profile_;
  double release_at_, allowance_, max_hold_, stretch_only_until_;
  double clock_ = 0.0, last_ = 0.0, commanded_ = 0.0, travel_ = 0.0;
  double cruise_start_;
  bool released_ = false, started_ = false;
  double stop_no_earlier_ = 0.0;  ///< real time: the release's lead time, once released
  int late_cycles_ = 0;
  double largest_gap_ = 0.0;
};

}  // namespace baxter_pivoting
